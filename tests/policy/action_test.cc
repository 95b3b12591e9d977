#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/policy/action_selection.h"
#include "common/policy/encoding.h"
#include "common/policy/mlp_policy.h"
#include "gtest/gtest.h"

namespace neuroaction::policy {
namespace {

TEST(ArgmaxActionTest, PicksLargestAndLowestIndexOnTies) {
  EXPECT_EQ(ArgmaxAction(std::vector<float>{0.1f, 0.3f, -2.0f, 0.2f, 0.0f}), 1);
  EXPECT_EQ(ArgmaxAction(std::vector<float>{0.5f, 0.7f, 0.7f, 0.7f, 0.1f}), 1);
  EXPECT_EQ(ArgmaxAction(std::vector<float>{0.0f, 0.0f, 0.0f, 0.0f, 0.0f}), 0);
  EXPECT_EQ(ArgmaxAction(std::vector<float>{-1.0f, -1.0f, -0.5f, -0.5f, -3.0f}), 2);
}

TEST(ArgmaxActionTest, NanCountsAsLargestLikeTorch) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(ArgmaxAction(std::vector<float>{5.0f, nan, 9.0f, nan}), 1);
}

// The case found by running our exported policies in SB3 2.4.1 / torch 1.13:
// logits one float32 ulp apart (0x3dcccccd = 0.1f, 0x3dccccce the next
// float) normalise to the same value (z = logit - logsumexp near -1.6, whose
// ulp is 1.2e-7), so Categorical(logits).probs has two equal maxima and
// torch.argmax takes the first.
TEST(DeterministicActionTest, LogitsOneUlpApartTieAndTheLowestIndexWinsAsInSb3) {
  const std::vector<float> logits = {std::bit_cast<float>(uint32_t{0x3dcccccd}),
                                     std::bit_cast<float>(uint32_t{0x3dccccce}), 0.0f, 0.0f, 0.0f};
  EXPECT_EQ(ArgmaxAction(logits), 1);
  EXPECT_EQ(DeterministicAction(logits), 0);
  std::vector<float> probabilities(logits.size());
  CategoricalProbabilities(logits, probabilities);
  EXPECT_EQ(std::bit_cast<uint32_t>(probabilities[0]), std::bit_cast<uint32_t>(probabilities[1]));
  EXPECT_GT(probabilities[0], probabilities[2]);
  // The same pair further down the row: still the lower index.
  const std::vector<float> shifted = {0.0f, -1.0f, std::bit_cast<float>(uint32_t{0x3dcccccd}),
                                      std::bit_cast<float>(uint32_t{0x3dccccce}), 0.05f};
  EXPECT_EQ(ArgmaxAction(shifted), 3);
  EXPECT_EQ(DeterministicAction(shifted), 2);
}

TEST(DeterministicActionTest, AgreesWithTheLogitArgmaxUnlessTheWinnersProbabilitiesTie) {
  std::mt19937_64 rng(5);
  // Logits of the size SB3's initialisation gives (action_net gain 0.01):
  // |logit| much below the logsumexp (about log 5), where near ties merge.
  std::normal_distribution<float> normal(0.0f, 0.1f);
  int ties = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<float> logits(5);
    for (float& logit : logits) logit = normal(rng);
    // Every fourth row gets a near-duplicate of its largest logit, a few ulps up.
    if (trial % 4 == 0) {
      const int best = ArgmaxAction(logits);
      const int other = (best + 1 + trial / 4 % 4) % 5;
      uint32_t bits = std::bit_cast<uint32_t>(logits[best]);
      bits += logits[best] >= 0 ? (trial / 16) % 3 + 1 : -((trial / 16) % 3 + 1);
      logits[other] = std::bit_cast<float>(bits);
    }
    std::vector<float> probabilities(5);
    CategoricalProbabilities(logits, probabilities);
    const int sb3 = DeterministicAction(logits);
    const int plain = ArgmaxAction(logits);
    double total = 0;
    for (float p : probabilities) total += p;
    ASSERT_NEAR(total, 1.0, 1e-6);
    for (int k = 0; k < 5; ++k) ASSERT_LE(probabilities[k], probabilities[sb3]) << "trial " << trial;
    for (int k = 0; k < sb3; ++k) ASSERT_LT(probabilities[k], probabilities[sb3]) << "trial " << trial;
    if (sb3 != plain) {
      ++ties;
      ASSERT_LT(sb3, plain);
      ASSERT_EQ(probabilities[sb3], probabilities[plain]);
      ASSERT_LT(logits[plain] - logits[sb3], 1e-6f * std::max(1.0f, std::abs(logits[plain])));
    }
  }
  // Most near-duplicates whose larger logit has the higher index tie.
  EXPECT_GT(ties, 1000) << ties << " of the 5000 near-duplicate rows tie";
}

TEST(DeterministicActionTest, ProbabilitiesMatchADoubleSoftmaxToFloatRounding) {
  const std::vector<float> logits = {0.5f, -1.0f, 2.0f, 0.0f, 1.0f};
  std::vector<float> probabilities(5);
  CategoricalProbabilities(logits, probabilities);
  double total = 0.0;
  for (float logit : logits) total += std::exp(static_cast<double>(logit));
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(probabilities[k], std::exp(static_cast<double>(logits[k])) / total, 3e-7) << k;
  }
  EXPECT_EQ(DeterministicAction(logits), 2);
}

TEST(DeterministicActionTest, NanOrInfiniteLogitsGiveNanProbabilitiesAndActionZeroAsTorch) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // torch: logsumexp of a row holding NaN or +inf is NaN (inf - inf), so every
  // probability is NaN and argmax returns the first index.
  EXPECT_EQ(DeterministicAction(std::vector<float>{1.0f, nan, 3.0f}), 0);
  EXPECT_EQ(DeterministicAction(std::vector<float>{1.0f, 2.0f, inf}), 0);
  // -inf logits are impossible actions; the others still compete.
  EXPECT_EQ(DeterministicAction(std::vector<float>{-inf, 0.5f, 2.0f, -inf}), 2);
}

std::vector<int> Draws(const std::vector<float>& logits, uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::vector<int> actions;
  for (int i = 0; i < count; ++i) actions.push_back(SampleSoftmaxAction(logits, rng));
  return actions;
}

TEST(SampleSoftmaxActionTest, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const std::vector<float> logits = {0.2f, -0.4f, 0.9f, 0.0f, 0.3f};
  EXPECT_EQ(Draws(logits, 42, 500), Draws(logits, 42, 500));
  EXPECT_NE(Draws(logits, 42, 500), Draws(logits, 43, 500));
}

TEST(SampleSoftmaxActionTest, FrequenciesFollowTheSoftmax) {
  const std::vector<float> logits = {0.5f, -1.0f, 2.0f, 0.0f, 1.0f};
  std::vector<double> probabilities(5);
  double total = 0.0;
  for (int k = 0; k < 5; ++k) total += std::exp(static_cast<double>(logits[k]));
  for (int k = 0; k < 5; ++k) probabilities[k] = std::exp(static_cast<double>(logits[k])) / total;

  constexpr int kDraws = 200000;
  std::vector<int> counts(5, 0);
  for (int action : Draws(logits, 7, kDraws)) ++counts[action];
  for (int k = 0; k < 5; ++k) {
    const double frequency = static_cast<double>(counts[k]) / kDraws;
    const double sigma = std::sqrt(probabilities[k] * (1.0 - probabilities[k]) / kDraws);
    EXPECT_NEAR(frequency, probabilities[k], 5.0 * sigma) << "action " << k;
  }
}

TEST(SampleSoftmaxActionTest, ZeroProbabilityActionsAreNeverDrawn) {
  const float minus_inf = -std::numeric_limits<float>::infinity();
  const std::vector<float> logits = {minus_inf, 0.0f, minus_inf, 0.0f, minus_inf};
  for (int action : Draws(logits, 3, 2000)) EXPECT_TRUE(action == 1 || action == 3) << action;
}

// A linear policy with zero weights has logits equal to its action_net bias.
MlpPolicy PolicyWithLogits(const std::vector<float>& logits) {
  PolicyArchitecture architecture;
  architecture.observation_size = 3;
  architecture.hidden_sizes = {};
  architecture.action_count = static_cast<int>(logits.size());
  MlpPolicy policy = *MlpPolicy::Zeros(architecture);
  std::span<float> bias = *policy.MutableTensor("action_net.bias");
  std::copy(logits.begin(), logits.end(), bias.begin());
  return policy;
}

TEST(MlpPolicyTest, ActFollowsSb3OnNearTies) {
  const MlpPolicy policy = PolicyWithLogits({std::bit_cast<float>(uint32_t{0x3dcccccd}),
                                             std::bit_cast<float>(uint32_t{0x3dccccce}), 0.0f, 0.0f, 0.0f});
  EXPECT_EQ(*policy.Act(std::vector<float>{0.3f, -0.2f, 0.9f}), 0);
}

TEST(MlpPolicyTest, ActIsArgmaxAndSampleActionIsSeededSoftmax) {
  const std::vector<float> logits = {0.1f, 1.5f, 1.5f, -0.3f, 0.0f};
  const MlpPolicy policy = PolicyWithLogits(logits);
  const std::vector<float> obs = {0.3f, -0.2f, 0.9f};
  EXPECT_EQ(*policy.Act(obs), 1);

  std::mt19937_64 a(11), b(11), reference(11);
  int ones_or_twos = 0;
  for (int i = 0; i < 1000; ++i) {
    const int action = *policy.SampleAction(obs, a);
    EXPECT_EQ(action, *policy.SampleAction(obs, b));
    EXPECT_EQ(action, SampleSoftmaxAction(logits, reference));
    ones_or_twos += action == 1 || action == 2;
  }
  // p(1) + p(2) = 2 e^1.5 / (e^0.1 + 2 e^1.5 + e^-0.3 + 1) ~ 0.76.
  EXPECT_GT(ones_or_twos, 650);
  EXPECT_LT(ones_or_twos, 830);
}

TEST(MlpPolicyTest, WrongObservationLengthIsRejected) {
  const MlpPolicy policy = *MlpPolicy::Zeros(PolicyArchitecture());
  const std::vector<float> obs(24, 0.0f);
  absl::StatusOr<int> action = policy.Act(obs);
  ASSERT_FALSE(action.ok());
  EXPECT_EQ(action.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(action.status().message().find("24"), absl::string_view::npos);
  EXPECT_NE(action.status().message().find("25"), absl::string_view::npos);
}

TEST(MlpPolicyTest, TensorsAreAddressedBySb3Names) {
  MlpPolicy policy = *MlpPolicy::Zeros(PolicyArchitecture());
  ASSERT_TRUE(policy.Tensor("mlp_extractor.policy_net.2.weight").ok());
  EXPECT_EQ(policy.Tensor("mlp_extractor.policy_net.2.weight")->size(), 32u * 32u);
  EXPECT_EQ(policy.Tensor("action_net.bias")->size(), 5u);
  EXPECT_EQ(policy.Tensor("mlp_extractor.policy_net.1.weight").status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(policy.Tensor("value_net.weight").status().code(), absl::StatusCode::kNotFound);

  // Row-major storage: element (row 1, column 2) of action_net.weight [5, 32].
  (*policy.MutableTensor("action_net.weight"))[1 * 32 + 2] = 0.5f;
  EXPECT_EQ(policy.layers().back().weight(1, 2), 0.5f);
}

}  // namespace
}  // namespace neuroaction::policy
