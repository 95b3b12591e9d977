#include "common/problem/local/policy_evaluation.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "common/highway/env.h"
#include "common/policy/encoding.h"
#include "common/policy/initialization.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec.h"
#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::problem {
namespace {

using testing::DefaultSpec;

Eigen::VectorXd UniformVector(int64_t dimension, uint64_t seed) {
  return testing::UniformDecisions(1, dimension, seed).row(0).transpose();
}

struct DirectSums {
  double high_speed = 0;
  double right_lane = 0;
  double collision = 0;
  std::vector<int> steps;
};

// The rollout written out with the simulator and the policy only.
DirectSums DirectRollout(const policy::MlpPolicy& policy, const std::vector<uint64_t>& seeds) {
  DirectSums totals;
  for (uint64_t seed : seeds) {
    highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
    std::span<const float> observation = env.Reset(seed);
    double high_speed = 0, right_lane = 0, collision = 0;
    int steps = 0;
    for (;;) {
      const int action = policy.Act(observation).value();
      const highway::StepResult& step = env.Step(action);
      ++steps;
      high_speed += step.rewards.high_speed;
      right_lane += step.rewards.right_lane;
      collision += step.rewards.collision;
      if (step.terminated || step.truncated) break;
      observation = step.observation;
    }
    totals.high_speed += high_speed;
    totals.right_lane += right_lane;
    totals.collision += collision;
    totals.steps.push_back(steps);
  }
  return totals;
}

void ExpectMatchesDirectRollout(const Eigen::VectorXd& x, const std::vector<uint64_t>& seeds) {
  const ProblemSpec spec = DefaultSpec();
  const policy::MlpPolicy policy = policy::DecodePolicy(spec.architecture, std::span<const double>(x.data(), x.size())).value();
  const DirectSums direct = DirectRollout(policy, seeds);
  const double episodes = static_cast<double>(seeds.size());

  absl::StatusOr<PolicyEvaluation> evaluation = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds);
  ASSERT_TRUE(evaluation.ok()) << evaluation.status();
  EXPECT_EQ(evaluation->objectives[0], -(direct.high_speed / episodes));
  EXPECT_EQ(evaluation->objectives[1], -(direct.right_lane / episodes));
  EXPECT_EQ(evaluation->objectives[2], direct.collision / episodes);
  ASSERT_EQ(evaluation->episodes.size(), seeds.size());
  for (size_t j = 0; j < seeds.size(); ++j) {
    EXPECT_EQ(evaluation->episodes[j].seed, seeds[j]);
    EXPECT_EQ(evaluation->episodes[j].steps, direct.steps[j]);
    EXPECT_LE(evaluation->episodes[j].steps, 40);
    // An episode is truncated at 40 steps unless it ended in a crash.
    EXPECT_EQ(evaluation->episodes[j].crashed, evaluation->episodes[j].collision > 0);
    EXPECT_EQ(evaluation->episodes[j].truncated, !evaluation->episodes[j].crashed);
  }
}

TEST(PolicyEvaluationTest, Sb3InitialisedPolicyMatchesADirectRollout) {
  const ProblemSpec spec = DefaultSpec();
  std::mt19937_64 rng(2024);
  const policy::MlpPolicy policy = policy::InitialPolicy(spec.architecture, rng).value();
  ExpectMatchesDirectRollout(policy::EncodePolicy(policy), {3, 14});
}

TEST(PolicyEvaluationTest, UniformRandomPoliciesMatchADirectRollout) {
  const ProblemSpec spec = DefaultSpec();
  for (uint64_t policy_seed : {1u, 2u, 3u, 4u}) {
    // Float32-representable, so decoding is exact and the test's policy is the evaluated one.
    const Eigen::VectorXd x = UniformVector(2053, policy_seed).cast<float>().cast<double>();
    ExpectMatchesDirectRollout(x, {100 + policy_seed, 200 + policy_seed, 300 + policy_seed});
  }
}

TEST(PolicyEvaluationTest, ObjectivesAreWithinTheirRanges) {
  const ProblemSpec spec = DefaultSpec();
  bool some_crash = false;
  bool some_speed = false;
  for (uint64_t policy_seed = 10; policy_seed < 20; ++policy_seed) {
    const Eigen::VectorXd x = UniformVector(2053, policy_seed);
    const std::vector<uint64_t> seeds = {policy_seed, policy_seed + 1000};
    const PolicyEvaluation evaluation = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds).value();
    EXPECT_GE(evaluation.objectives[0], -40.0);
    EXPECT_LE(evaluation.objectives[0], 0.0);
    EXPECT_GE(evaluation.objectives[1], -40.0);
    EXPECT_LE(evaluation.objectives[1], 0.0);
    EXPECT_GE(evaluation.objectives[2], 0.0);
    EXPECT_LE(evaluation.objectives[2], 1.0);
    EXPECT_FALSE(std::signbit(evaluation.objectives[0]) && evaluation.objectives[0] == 0.0) << "-0 written";
    some_crash = some_crash || evaluation.objectives[2] > 0;
    some_speed = some_speed || evaluation.objectives[0] < 0;
  }
  // Random policies on highway-v0 crash often and sometimes drive fast; a
  // rollout that never did either would mean the rewards are not summed.
  EXPECT_TRUE(some_crash);
  EXPECT_TRUE(some_speed);
}

TEST(PolicyEvaluationTest, WeightedScalingMultipliesTheRewardWeights) {
  ProblemSpec raw = DefaultSpec();
  ProblemSpec weighted = raw;
  weighted.scaling = ObjectiveScaling::kWeighted;
  weighted.env.high_speed_reward = 0.4;
  weighted.env.right_lane_reward = 0.1;
  weighted.env.collision_reward = -1.0;
  const Eigen::VectorXd x = UniformVector(2053, 77);
  const std::vector<uint64_t> seeds = {8, 9};
  const PolicyEvaluation a = EvaluatePolicy(raw, std::span<const double>(x.data(), x.size()), seeds).value();
  const PolicyEvaluation b = EvaluatePolicy(weighted, std::span<const double>(x.data(), x.size()), seeds).value();
  double speed = 0, right_lane = 0, collision = 0;
  for (const EpisodeOutcome& e : a.episodes) {
    speed += e.high_speed;
    right_lane += e.right_lane;
    collision += e.collision;
  }
  EXPECT_EQ(b.objectives[0], -(0.4 * (speed / 2)));
  EXPECT_EQ(b.objectives[1], -(0.1 * (right_lane / 2)));
  EXPECT_EQ(b.objectives[2], 1.0 * (collision / 2));
  EXPECT_EQ(DefaultReferencePoint(ObjectiveScaling::kWeighted, weighted.env), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(DefaultReferencePoint(ObjectiveScaling::kRaw, raw.env), Eigen::Vector3d(0, 0, 1));
  weighted.env.collision_reward = -2.5;
  EXPECT_EQ(DefaultReferencePoint(ObjectiveScaling::kWeighted, weighted.env), Eigen::Vector3d(0, 0, 2.5));
}

TEST(PolicyEvaluationTest, SameInputsGiveTheSameBitsOnAnotherThread) {
  const ProblemSpec spec = DefaultSpec();
  const Eigen::VectorXd x = UniformVector(2053, 5);
  const std::vector<uint64_t> seeds = {21, 22};
  const PolicyEvaluation here = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds).value();
  PolicyEvaluation there;
  std::thread worker([&] { there = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds).value(); });
  worker.join();
  EXPECT_EQ(here.objectives, there.objectives);
}

TEST(PolicyEvaluationTest, StochasticActionsAreReproducible) {
  ProblemSpec spec = DefaultSpec();
  spec.stochastic_actions = true;
  const Eigen::VectorXd x = UniformVector(2053, 6);
  const std::vector<uint64_t> seeds = {31, 32};
  const PolicyEvaluation a = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds).value();
  const PolicyEvaluation b = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds).value();
  EXPECT_EQ(a.objectives, b.objectives);
}

TEST(PolicyEvaluationTest, RejectsBadInputs) {
  const ProblemSpec spec = DefaultSpec();
  Eigen::VectorXd x = UniformVector(2053, 1);
  const std::vector<uint64_t> seeds = {1};
  EXPECT_FALSE(EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), {}).ok());
  EXPECT_FALSE(EvaluatePolicy(spec, std::span<const double>(x.data(), 2052), seeds).ok());
  x[17] = std::nan("");
  absl::StatusOr<PolicyEvaluation> bad = EvaluatePolicy(spec, std::span<const double>(x.data(), x.size()), seeds);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ProblemSpecTest, JsonRoundTripKeepsEverything) {
  ProblemSpec spec = DefaultSpec();
  spec.env.lanes_count = 3;
  spec.scaling = ObjectiveScaling::kWeighted;
  spec.stochastic_actions = true;
  spec.architecture = *ArchitectureFor(spec.env, {16}, policy::Activation::kRelu);
  absl::StatusOr<ProblemSpec> back = ProblemSpecFromJson(ProblemSpecToJson(spec));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(ProblemSpecToJson(*back), ProblemSpecToJson(spec));
  EXPECT_EQ(back->architecture, spec.architecture);
  EXPECT_EQ(back->env.lanes_count, 3);
  EXPECT_EQ(back->scaling, ObjectiveScaling::kWeighted);
  EXPECT_TRUE(back->stochastic_actions);
}

TEST(ProblemSpecTest, ArchitectureFollowsTheEnv) {
  highway::EnvConfig env;
  EXPECT_EQ(policy::ParameterCount(*ArchitectureFor(env, {32, 32}, policy::Activation::kTanh)), 2053);
  env.observation.vehicles_count = 7;
  const policy::PolicyArchitecture wider = *ArchitectureFor(env, {32, 32}, policy::Activation::kTanh);
  EXPECT_EQ(wider.observation_size, 35);
  ProblemSpec mismatched = DefaultSpec();
  mismatched.env = env;
  EXPECT_FALSE(ValidateProblemSpec(mismatched).ok());
}

}  // namespace
}  // namespace neuroaction::problem
