// What one episode of a policy yields: the undiscounted sums of highway-env's
// info["rewards"] components over its policy steps, and how it ended. The
// objective vector of a decision vector is computed from these
// (ObjectivesFromEpisodes in objectives.h); evaluators may also return them.
#pragma once

#include <cstdint>

namespace neuroaction::problem {

// One rollout: Reset(seed), then Step(action) until terminated or truncated
// (highway-v0: a crash, or `duration` = 40 policy steps).
struct EpisodeOutcome {
  uint64_t seed = 0;
  int steps = 0;
  // Undiscounted sums over the episode of info["rewards"].
  double high_speed = 0;
  double right_lane = 0;
  double collision = 0;
  double on_road = 0;
  // Undiscounted return of highway-env's scalar reward (for comparisons).
  double reward = 0;
  // Policy steps after which the ego's target lane differs from before the
  // step (a lane change begun; a LANE_LEFT in the leftmost lane is none).
  int lane_changes = 0;
  bool crashed = false;    // ended by a collision
  bool truncated = false;  // ended by the time limit

  friend bool operator==(const EpisodeOutcome&, const EpisodeOutcome&) = default;
};

}  // namespace neuroaction::problem
