// The driving objectives of NeuroAction (README "Running an experiment (one machine)"), all minimised:
//   f = (speed, right_lane, collision)
//   speed      = -w_s * (1/E) sum_j sum_t high_speed_t(s_j)
//   right_lane = -w_r * (1/E) sum_j sum_t right_lane_t(s_j)
//   collision  =  w_c * (1/E) sum_j sum_t collision_t(s_j)
// over E episodes with seeds s_1..s_E, reward components as highway-env's
// info["rewards"], undiscounted. Raw scaling has w = (1, 1, 1), so speed and
// right_lane lie in [-duration, 0] and collision in [0, 1] (an episode ends at
// its first crash). Weighted scaling takes w from the environment's reward
// weights: (high_speed_reward, right_lane_reward, |collision_reward|),
// (0.4, 0.1, 1) for highway-v0.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/highway/config.h"
#include "common/problem/episode_outcome.h"

namespace neuroaction::problem {

inline constexpr int kObjectiveCount = 3;

// Names carried with every objective vector, in order.
inline constexpr std::array<std::string_view, kObjectiveCount> kObjectiveNames = {"speed", "right_lane",
                                                                                  "collision"};

enum class ObjectiveScaling { kRaw, kWeighted };

// "raw" / "weighted".
std::string ObjectiveScalingName(ObjectiveScaling scaling);
absl::StatusOr<ObjectiveScaling> ParseObjectiveScaling(std::string_view name);

// w above, one factor per objective (all positive for highway-v0).
Eigen::Vector3d ObjectiveWeights(ObjectiveScaling scaling, const highway::EnvConfig& env);

// The worst achievable objective vector, the default hypervolume reference
// point: (0, 0, w_c), i.e. (0, 0, 1) for raw scaling. A policy that never
// gains speed or right-lane reward, or crashes in every episode, adds no volume.
Eigen::Vector3d DefaultReferencePoint(ObjectiveScaling scaling, const highway::EnvConfig& env);

// The objective vector of a set of episodes (at least one). Summation order
// (so that an independent rollout can reproduce the values exactly): each
// episode's component sums are added in the given (seed) order starting from
// 0.0, the totals divided by E, multiplied by the weight, and subtracted from
// 0.0 for speed and right_lane (a zero sum gives +0, not -0).
Eigen::Vector3d ObjectivesFromEpisodes(std::span<const EpisodeOutcome> episodes, const Eigen::Vector3d& weights);

}  // namespace neuroaction::problem
