#include "common/baseline/reinforce.h"

#include <cstdint>
#include <random>
#include <vector>

#include "common/highway/env.h"
#include "common/policy/encoding.h"
#include "common/policy/initialization.h"
#include "common/problem/objectives.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/problem_spec.h"
#include "common/problem/seed_derivation.h"
#include "gtest/gtest.h"
#include "tests/baseline/relu_spec.h"

namespace neuroaction::baseline {
namespace {

using testing::ReluSpec;

SampledEpisode EpisodeWithRewards(std::vector<double> rewards) {
  SampledEpisode episode;
  episode.rewards = std::move(rewards);
  episode.actions.assign(episode.rewards.size(), 1);
  episode.observations.assign(episode.rewards.size() * 25, 0.0f);
  return episode;
}

TEST(ScalarisedReward, IsMinusTheWeightedObjectiveContribution) {
  problem::ProblemSpec spec = ReluSpec();
  EXPECT_EQ(ScalarisedRewardCoefficients(spec, Eigen::Vector3d(0.5, 0.25, 0.25)), Eigen::Vector3d(0.5, 0.25, -0.25));
  spec.scaling = problem::ObjectiveScaling::kWeighted;  // (0.4, 0.1, 1) for highway-v0
  const Eigen::Vector3d weighted = ScalarisedRewardCoefficients(spec, Eigen::Vector3d(0.5, 0.25, 0.25));
  EXPECT_DOUBLE_EQ(weighted[0], 0.2);
  EXPECT_DOUBLE_EQ(weighted[1], 0.025);
  EXPECT_DOUBLE_EQ(weighted[2], -0.25);
}

// Rewards-to-go minus the per-step mean over the episodes that reached the step.
TEST(BaselineSubtractedReturns, SubtractsTheBatchMeanAtEachStep) {
  const std::vector<SampledEpisode> batch = {EpisodeWithRewards({1, 2, 3}), EpisodeWithRewards({4, 0}),
                                             EpisodeWithRewards({0})};
  // G: (6, 5, 3), (4, 0), (0); b_0 = 10/3, b_1 = 2.5, b_2 = 3.
  const std::vector<std::vector<double>> advantages = BaselineSubtractedReturns(batch, 1.0);
  ASSERT_EQ(advantages.size(), 3u);
  EXPECT_DOUBLE_EQ(advantages[0][0], 6.0 - 10.0 / 3.0);
  EXPECT_DOUBLE_EQ(advantages[0][1], 2.5);
  EXPECT_DOUBLE_EQ(advantages[0][2], 0.0);  // alone at step 2
  EXPECT_DOUBLE_EQ(advantages[1][0], 4.0 - 10.0 / 3.0);
  EXPECT_DOUBLE_EQ(advantages[1][1], -2.5);
  EXPECT_DOUBLE_EQ(advantages[2][0], -10.0 / 3.0);

  // Discounted: G_0 = 1 + 0.5 * 2 + 0.25 * 3 for the first episode.
  const std::vector<std::vector<double>> discounted = BaselineSubtractedReturns(batch, 0.5);
  EXPECT_DOUBLE_EQ(discounted[0][0], 2.75 - (2.75 + 4.0 + 0.0) / 3.0);
}

// The sampled episode's sums are those of the same actions replayed; its
// scalarised rewards add up to -w.f of the episode.
TEST(SampleEpisode, RecordsWhatTheObjectivesMeasure) {
  const problem::ProblemSpec spec = ReluSpec();
  const policy::MlpPolicy policy = policy::InitialPolicy(spec.architecture, uint64_t{5}).value();
  const Eigen::Vector3d weight(0.2, 0.3, 0.5);
  highway::Env env = highway::Env::Create(spec.env).value();
  std::mt19937_64 rng(9);
  const SampledEpisode episode =
      SampleEpisode(policy, env, 1234, ScalarisedRewardCoefficients(spec, weight), rng).value();
  ASSERT_EQ(static_cast<int>(episode.actions.size()), episode.outcome.steps);
  ASSERT_EQ(episode.observations.size(), episode.actions.size() * 25);

  highway::Env replay = highway::Env::Create(spec.env).value();
  std::span<const float> observation = replay.Reset(1234);
  double high_speed = 0, right_lane = 0, collision = 0;
  for (size_t t = 0; t < episode.actions.size(); ++t) {
    EXPECT_TRUE(std::equal(observation.begin(), observation.end(), episode.observations.begin() + t * 25)) << t;
    const highway::StepResult& step = replay.Step(episode.actions[t]);
    high_speed += step.rewards.high_speed;
    right_lane += step.rewards.right_lane;
    collision += step.rewards.collision;
    observation = step.observation;
  }
  EXPECT_EQ(episode.outcome.high_speed, high_speed);
  EXPECT_EQ(episode.outcome.right_lane, right_lane);
  EXPECT_EQ(episode.outcome.collision, collision);
  double scalarised = 0;
  for (double reward : episode.rewards) scalarised += reward;
  const Eigen::Vector3d f = problem::ObjectivesFromEpisodes(std::span(&episode.outcome, 1), Eigen::Vector3d::Ones());
  EXPECT_NEAR(scalarised, -weight.dot(f), 1e-12);
  // The initial policy's softmax is near uniform: the draws vary.
  EXPECT_NE(std::count(episode.actions.begin(), episode.actions.end(), episode.actions[0]),
            static_cast<std::ptrdiff_t>(episode.actions.size()));
}

// Deterministic (argmax) scalarised return, mean over fixed seeds.
double GreedyScalarisedReturn(const problem::ProblemSpec& spec, const Eigen::VectorXd& parameters,
                              const Eigen::Vector3d& weight, const std::vector<uint64_t>& seeds) {
  const problem::PolicyEvaluation evaluation =
      problem::EvaluatePolicy(spec, std::span<const double>(parameters.data(), parameters.size()), seeds).value();
  return -weight.dot(evaluation.objectives);
}

// A real improvement on a tiny budget: trained to stay right (w = (0, 1, 0))
// for 8 updates of 8 episodes, the greedy policy's right-lane return on 20
// held-out seeds rises well above the initial policy's.
TEST(ReinforceLearner, ImprovesTheScalarisedReturnOnATinyBudget) {
  const problem::ProblemSpec spec = ReluSpec();
  const Eigen::Vector3d weight(0.0, 1.0, 0.0);
  const policy::MlpPolicy initial = policy::InitialPolicy(spec.architecture, uint64_t{21}).value();
  ReinforceSettings settings;
  settings.adam.learning_rate = 0.01;
  ReinforceLearner learner = ReinforceLearner::Create(spec, weight, settings, initial, 77).value();
  const Eigen::VectorXd start = learner.parameters();
  highway::Env env = highway::Env::Create(spec.env).value();
  for (int update = 1; update <= 8; ++update) {
    ASSERT_TRUE(learner.Update(env, problem::TrainingSeeds(1, update, 8)).ok());
  }
  const std::vector<uint64_t> held_out = problem::TestSeeds(1, 20);
  const double before = GreedyScalarisedReturn(spec, start, weight, held_out);
  const double after = GreedyScalarisedReturn(spec, learner.parameters(), weight, held_out);
  RecordProperty("before", std::to_string(before));
  RecordProperty("after", std::to_string(after));
  EXPECT_GT(after, before + 5.0) << "before " << before << ", after " << after;
}

TEST(ReinforceLearner, RejectsBadSettingsAndAMismatchedPolicy) {
  const problem::ProblemSpec spec = ReluSpec();
  const policy::MlpPolicy initial = policy::InitialPolicy(spec.architecture, uint64_t{1}).value();
  ReinforceSettings settings;
  settings.discount = 1.5;
  EXPECT_EQ(ReinforceLearner::Create(spec, Eigen::Vector3d(1, 0, 0), settings, initial, 1).status().message(),
            "REINFORCE discount = 1.5: expected a number in [0, 1]");
  policy::PolicyArchitecture tanh = spec.architecture;
  tanh.activation = policy::Activation::kTanh;
  const policy::MlpPolicy other = policy::InitialPolicy(tanh, uint64_t{1}).value();
  EXPECT_EQ(ReinforceLearner::Create(spec, Eigen::Vector3d(1, 0, 0), ReinforceSettings{}, other, 1).status().message(),
            "initial policy is 25 -> 32 tanh -> 32 tanh -> 5, expected 25 -> 32 relu -> 32 relu -> 5");
}

}  // namespace
}  // namespace neuroaction::baseline
