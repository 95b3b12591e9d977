#include "common/wire/episode_outcome_proto.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace neuroaction::wire {

void EpisodeOutcomeToProto(const problem::EpisodeOutcome& outcome, v1::EpisodeOutcome* message) {
  message->set_seed(outcome.seed);
  message->set_steps(outcome.steps);
  message->set_high_speed(outcome.high_speed);
  message->set_right_lane(outcome.right_lane);
  message->set_collision(outcome.collision);
  message->set_on_road(outcome.on_road);
  message->set_reward(outcome.reward);
  message->set_crashed(outcome.crashed);
  message->set_truncated(outcome.truncated);
  message->set_lane_changes(outcome.lane_changes);
}

absl::StatusOr<problem::EpisodeOutcome> EpisodeOutcomeFromProto(const v1::EpisodeOutcome& message) {
  const std::string episode = absl::StrCat("episode of seed ", message.seed());
  if (message.steps() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat(episode, ": steps = ", message.steps(), ", expected at least one policy step"));
  }
  struct Sum {
    const char* name;
    double value;
  };
  for (const Sum& sum : {Sum{"high_speed", message.high_speed()}, Sum{"right_lane", message.right_lane()},
                         Sum{"collision", message.collision()}, Sum{"on_road", message.on_road()},
                         Sum{"reward", message.reward()}}) {
    if (!std::isfinite(sum.value)) {
      return absl::InvalidArgumentError(absl::StrCat(episode, ": ", sum.name, " = ", sum.value, ", expected a finite sum"));
    }
  }
  if (message.crashed() && message.truncated()) {
    return absl::InvalidArgumentError(absl::StrCat(episode, ": both crashed and truncated, expected at most one"));
  }
  if (message.lane_changes() < 0 || message.lane_changes() > message.steps()) {
    return absl::InvalidArgumentError(absl::StrCat(episode, ": lane_changes = ", message.lane_changes(),
                                                   ", expected 0 to steps (", message.steps(), ")"));
  }
  problem::EpisodeOutcome outcome;
  outcome.seed = message.seed();
  outcome.steps = message.steps();
  outcome.high_speed = message.high_speed();
  outcome.right_lane = message.right_lane();
  outcome.collision = message.collision();
  outcome.on_road = message.on_road();
  outcome.reward = message.reward();
  outcome.crashed = message.crashed();
  outcome.truncated = message.truncated();
  outcome.lane_changes = message.lane_changes();
  return outcome;
}

}  // namespace neuroaction::wire
