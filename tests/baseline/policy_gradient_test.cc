#include "common/baseline/policy_gradient.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "common/highway/env.h"
#include "common/policy/encoding.h"
#include "common/policy/initialization.h"
#include "common/policy/mlp_policy.h"
#include "gtest/gtest.h"

namespace neuroaction::baseline {
namespace {

struct Sample {
  std::vector<float> observation;
  int action = 0;
  double coefficient = 0;
};

// Observations the policy really sees: a few steps of highway-v0 from
// several seeds, with arbitrary actions and score coefficients.
std::vector<Sample> DrivingSamples(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  std::vector<Sample> samples;
  std::span<const float> observation = env.Reset(seed);
  while (static_cast<int>(samples.size()) < count) {
    const int action = static_cast<int>(rng() % 5);
    const double coefficient = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 4.0 - 2.0;
    samples.push_back({std::vector<float>(observation.begin(), observation.end()), action, coefficient});
    const highway::StepResult& step = env.Step(action);
    observation = (step.terminated || step.truncated) ? env.Reset(rng() >> 33) : step.observation;
  }
  return samples;
}

double ScoreSum(const PolicyGradientNetwork& network, const Eigen::VectorXd& parameters,
                const std::vector<Sample>& samples) {
  const std::span<const double> view(parameters.data(), static_cast<size_t>(parameters.size()));
  double sum = 0.0;
  for (const Sample& sample : samples) {
    sum += sample.coefficient * network.LogProbability(view, sample.observation, sample.action);
  }
  return sum;
}

// Parameters of an SB3-initialised network with its action layer scaled up,
// so the softmax is far from uniform and every layer's gradient matters.
Eigen::VectorXd TestParameters(const policy::PolicyArchitecture& architecture, uint64_t seed) {
  policy::MlpPolicy policy = policy::InitialPolicy(architecture, seed).value();
  std::span<float> action_weight = policy.MutableTensor(policy::kActionWeightName).value();
  for (float& value : action_weight) value *= 100.0f;
  std::span<float> first_bias = policy.MutableTensor(policy::HiddenBiasName(0)).value();
  for (size_t i = 0; i < first_bias.size(); ++i) first_bias[i] = 0.05f * static_cast<float>(i % 7) - 0.15f;
  return policy::EncodePolicy(policy);
}

class GradientCheck : public ::testing::TestWithParam<policy::Activation> {};

// Backpropagation against central finite differences in every one of the
// 2053 coordinates.
TEST_P(GradientCheck, MatchesCentralDifferencesInEveryParameter) {
  policy::PolicyArchitecture architecture;
  architecture.activation = GetParam();
  const PolicyGradientNetwork network = PolicyGradientNetwork::Create(architecture).value();
  ASSERT_EQ(network.parameter_count(), 2053);
  Eigen::VectorXd parameters = TestParameters(architecture, 7);
  const std::vector<Sample> samples = DrivingSamples(12, 3);

  Eigen::VectorXd analytic = Eigen::VectorXd::Zero(network.parameter_count());
  const std::span<const double> view(parameters.data(), static_cast<size_t>(parameters.size()));
  for (const Sample& sample : samples) {
    const double log_probability = network.AccumulateLogProbabilityGradient(view, sample.observation, sample.action,
                                                                            sample.coefficient, analytic);
    EXPECT_DOUBLE_EQ(log_probability, network.LogProbability(view, sample.observation, sample.action));
  }
  ASSERT_GT(analytic.norm(), 1e-3);

  const double h = 1e-6;
  double worst = 0.0;
  int nonzero = 0;
  for (int64_t j = 0; j < network.parameter_count(); ++j) {
    const double saved = parameters[j];
    parameters[j] = saved + h;
    const double up = ScoreSum(network, parameters, samples);
    parameters[j] = saved - h;
    const double down = ScoreSum(network, parameters, samples);
    parameters[j] = saved;
    const double numeric = (up - down) / (2.0 * h);
    worst = std::max(worst, std::abs(numeric - analytic[j]) / (1e-6 + std::abs(analytic[j])));
    nonzero += analytic[j] != 0.0;
    ASSERT_NEAR(analytic[j], numeric, 1e-6 + 1e-5 * std::abs(numeric)) << "parameter " << j;
  }
  EXPECT_GT(nonzero, 1000);  // every layer takes part
  RecordProperty("worst_relative_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Activations, GradientCheck,
                         ::testing::Values(policy::Activation::kRelu, policy::Activation::kTanh),
                         [](const ::testing::TestParamInfo<policy::Activation>& info) {
                           return policy::ActivationName(info.param);
                         });

// The double network computes the float32 MlpPolicy's function: logits agree
// to float rounding, so the gradient is that of the policy that drives.
TEST(PolicyGradientNetwork, LogitsAgreeWithTheFloatPolicy) {
  policy::PolicyArchitecture architecture;
  architecture.activation = policy::Activation::kRelu;
  const PolicyGradientNetwork network = PolicyGradientNetwork::Create(architecture).value();
  const Eigen::VectorXd parameters = TestParameters(architecture, 11);
  const policy::MlpPolicy policy =
      policy::DecodePolicy(architecture, std::span<const double>(parameters.data(), parameters.size())).value();
  for (const Sample& sample : DrivingSamples(20, 5)) {
    const Eigen::VectorXd logits =
        network.Logits(std::span<const double>(parameters.data(), parameters.size()), sample.observation);
    const Eigen::VectorXf expected = policy.Logits(sample.observation).value();
    for (int a = 0; a < 5; ++a) EXPECT_NEAR(logits[a], expected[a], 1e-5 * (1.0 + std::abs(expected[a])));
  }
}

TEST(LogSoftmax, IsStableForLargeLogits) {
  const Eigen::VectorXd logits = (Eigen::VectorXd(3) << 1000.0, 999.0, -1000.0).finished();
  EXPECT_NEAR(LogSoftmax(logits, 0), -std::log1p(std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(LogSoftmax(logits, 1), -1.0 - std::log1p(std::exp(-1.0)), 1e-12);
  EXPECT_TRUE(std::isfinite(LogSoftmax(logits, 2)));
}

TEST(PolicyGradientNetwork, RejectsAnInvalidArchitecture) {
  policy::PolicyArchitecture architecture;
  architecture.hidden_sizes = {32, 0};
  EXPECT_FALSE(PolicyGradientNetwork::Create(architecture).ok());
}

}  // namespace
}  // namespace neuroaction::baseline
