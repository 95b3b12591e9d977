// Evaluating one decision vector: decode it into the policy network, drive
// one episode per seed, and turn the episodes' reward sums into the
// objective vector of objectives.h. A pure function of (spec, vector,
// seeds): the same inputs give the same objectives bit for bit on any thread.
//
// Summation order (so that an independent rollout can reproduce the values
// exactly): each component is summed over an episode's policy steps in time
// order, starting from 0.0; the episode sums are added in seed order,
// starting from 0.0; the total is divided by E, then multiplied by the
// objective weight, then subtracted from 0.0 for speed and right_lane (so a
// zero sum gives +0, not -0).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/highway/env.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/episode_outcome.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::problem {

struct PolicyEvaluation {
  Eigen::Vector3d objectives;  // names: kObjectiveNames
  std::vector<EpisodeOutcome> episodes;  // in seed order
};

// Chooses the action for an observation (valid until the next Step).
using ActionChooser = std::function<absl::StatusOr<int>(std::span<const float> observation)>;
// Sees the result of each policy step.
using StepObserver = std::function<void(const highway::StepResult& step)>;

// One rollout: Reset(seed), then Step(choose(observation)) until terminated or
// truncated, the reward components summed in time order. Every rollout of
// the project goes through here, so all sum alike.
absl::StatusOr<EpisodeOutcome> DriveEpisode(highway::Env& env, uint64_t seed, const ActionChooser& choose,
                                            const StepObserver& observe = nullptr);

// Runs one episode of `policy` in `env` (whose config must be the one the
// policy was built for). Reusing one Env across episodes avoids reallocating.
absl::StatusOr<EpisodeOutcome> RunEpisode(const policy::MlpPolicy& policy, highway::Env& env, uint64_t seed,
                                          bool stochastic_actions);

// Decodes `decision_vector` with SB3's layout for spec.architecture and
// evaluates it on `seeds` (at least one). InvalidArgument for a vector of the
// wrong length or with non-finite values, or no seeds.
absl::StatusOr<PolicyEvaluation> EvaluatePolicy(const ProblemSpec& spec, std::span<const double> decision_vector,
                                                std::span<const uint64_t> seeds);

}  // namespace neuroaction::problem
