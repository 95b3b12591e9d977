#include "common/problem/local/policy_evaluation.h"

#include <random>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/policy/encoding.h"
#include "common/problem/seed_derivation.h"

namespace neuroaction::problem {

absl::StatusOr<EpisodeOutcome> DriveEpisode(highway::Env& env, uint64_t seed, const ActionChooser& choose,
                                            const StepObserver& observe) {
  EpisodeOutcome outcome;
  outcome.seed = seed;
  std::span<const float> observation = env.Reset(seed);
  while (true) {
    absl::StatusOr<int> action = choose(observation);
    if (!action.ok()) return action.status();
    if (random::Result<void> valid = env.CheckAction(*action); !valid.ok()) {
      return absl::InternalError(absl::StrCat("highway env at step ", outcome.steps, " of seed ", seed, ": ",
                                              valid.error()));
    }
    const int target_lane = env.scene().vehicles.front().target_lane;
    const highway::StepResult& step = env.Step(*action);
    ++outcome.steps;
    outcome.high_speed += step.rewards.high_speed;
    outcome.right_lane += step.rewards.right_lane;
    outcome.collision += step.rewards.collision;
    outcome.on_road += step.rewards.on_road;
    outcome.reward += step.reward;
    if (env.scene().vehicles.front().target_lane != target_lane) ++outcome.lane_changes;
    if (observe) observe(step);
    if (step.terminated || step.truncated) {
      outcome.crashed = step.crashed;
      outcome.truncated = step.truncated && !step.terminated;
      return outcome;
    }
    observation = step.observation;
  }
}

absl::StatusOr<EpisodeOutcome> RunEpisode(const policy::MlpPolicy& policy, highway::Env& env, uint64_t seed,
                                          bool stochastic_actions) {
  std::mt19937_64 action_rng(DeriveSeed(seed, SeedStream::kActionSampling, 0, 0));
  return DriveEpisode(env, seed, [&](std::span<const float> observation) {
    return stochastic_actions ? policy.SampleAction(observation, action_rng) : policy.Act(observation);
  });
}

absl::StatusOr<PolicyEvaluation> EvaluatePolicy(const ProblemSpec& spec, std::span<const double> decision_vector,
                                                std::span<const uint64_t> seeds) {
  if (seeds.empty()) return absl::InvalidArgumentError("EvaluatePolicy: no episode seeds, expected at least one");
  if (absl::Status status = ValidateProblemSpec(spec); !status.ok()) return status;
  absl::StatusOr<policy::MlpPolicy> policy = policy::DecodePolicy(spec.architecture, decision_vector);
  if (!policy.ok()) return policy.status();
  random::Result<highway::Env> created = highway::Env::Create(spec.env);
  if (!created.ok()) return absl::InvalidArgumentError(absl::StrCat("env config: ", created.error()));
  highway::Env& env = created.value();
  PolicyEvaluation evaluation;
  evaluation.episodes.reserve(seeds.size());
  for (uint64_t seed : seeds) {
    absl::StatusOr<EpisodeOutcome> outcome = RunEpisode(*policy, env, seed, spec.stochastic_actions);
    if (!outcome.ok()) return outcome.status();
    evaluation.episodes.push_back(*outcome);
  }
  evaluation.objectives = ObjectivesFromEpisodes(evaluation.episodes, ObjectiveWeights(spec.scaling, spec.env));
  return evaluation;
}

}  // namespace neuroaction::problem
