#include "common/problem/objectives.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace neuroaction::problem {

std::string ObjectiveScalingName(ObjectiveScaling scaling) {
  return scaling == ObjectiveScaling::kRaw ? "raw" : "weighted";
}

absl::StatusOr<ObjectiveScaling> ParseObjectiveScaling(std::string_view name) {
  if (name == "raw") return ObjectiveScaling::kRaw;
  if (name == "weighted") return ObjectiveScaling::kWeighted;
  return absl::InvalidArgumentError(
      absl::StrCat("objective scaling '", std::string(name), "' is unknown, expected raw or weighted"));
}

Eigen::Vector3d ObjectiveWeights(ObjectiveScaling scaling, const highway::EnvConfig& env) {
  if (scaling == ObjectiveScaling::kRaw) return Eigen::Vector3d::Ones();
  return Eigen::Vector3d(env.high_speed_reward, env.right_lane_reward, std::abs(env.collision_reward));
}

Eigen::Vector3d DefaultReferencePoint(ObjectiveScaling scaling, const highway::EnvConfig& env) {
  return Eigen::Vector3d(0.0, 0.0, ObjectiveWeights(scaling, env)[2]);
}

Eigen::Vector3d ObjectivesFromEpisodes(std::span<const EpisodeOutcome> episodes, const Eigen::Vector3d& weights) {
  double speed = 0.0;
  double right_lane = 0.0;
  double collision = 0.0;
  for (const EpisodeOutcome& episode : episodes) {
    speed += episode.high_speed;
    right_lane += episode.right_lane;
    collision += episode.collision;
  }
  const double count = static_cast<double>(episodes.size());
  // 0.0 - x rather than -x: a zero sum gives +0, which prints as 0, not -0.
  return Eigen::Vector3d(0.0 - weights[0] * (speed / count), 0.0 - weights[1] * (right_lane / count),
                         weights[2] * (collision / count));
}

}  // namespace neuroaction::problem
