// Configuration of the highway task: every highway-env `highway-v0` config key
// that changes the task, with highway-env 1.12.1's defaults. Rendering-only
// keys have no counterpart here (the JSON reader accepts and ignores them).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/random/result.h"

namespace neuroaction::highway {

// Columns of the Kinematics observation (highway-env feature names).
enum class Feature { kPresence, kX, kY, kVx, kVy, kHeading, kCosH, kSinH, kCosD, kSinD, kLongOff, kLatOff, kAngOff };

std::optional<Feature> FeatureFromName(const std::string& name);
const char* FeatureName(Feature feature);

// Bounds that keep an episode finite and an Env small (highway-env itself
// has none: "duration": 1e9 would run for ever, an observation of a million
// rows would exhaust memory). docs/inputs.md lists them with every key.
inline constexpr int kMaxSimulationFrequency = 1000;  // Hz; policy_frequency divides it
inline constexpr double kMaxDuration = 3600;          // seconds of env.time per episode
inline constexpr int kMaxLanesCount = 100;
inline constexpr int kMaxVehiclesCount = 1000;        // other vehicles on the road
inline constexpr int kMaxObservedVehicles = 1000;     // rows of the observation
inline constexpr int kMaxFeatures = 64;               // columns of the observation
inline constexpr int kMaxTargetSpeeds = 100;
inline constexpr double kMaxSpacing = 100;            // ego_spacing and vehicles_density

struct FeatureRange {
  double low = 0;
  double high = 0;
};

// KinematicObservation's parameters ("observation" sub-dict).
struct ObservationConfig {
  int vehicles_count = 5;
  std::vector<Feature> features = {Feature::kPresence, Feature::kX, Feature::kY, Feature::kVx, Feature::kVy};
  // Unset = highway-env's defaults (x: +-5 MAX_SPEED, y: +-lane width * lanes,
  // vx/vy: +-2 MAX_SPEED), fixed at the first observation of an episode.
  std::optional<FeatureRange> x_range, y_range, vx_range, vy_range;
  bool absolute = false;
  bool normalize = true;
  bool clip = true;
  bool see_behind = false;
  bool observe_intentions = false;
};

// DiscreteMetaAction's parameters ("action" sub-dict).
struct ActionConfig {
  std::vector<double> target_speeds = {20.0, 25.0, 30.0};
  bool longitudinal = true;
  bool lateral = true;
};

struct EnvConfig {
  int simulation_frequency = 15;  // Hz
  int policy_frequency = 1;       // Hz
  int lanes_count = 4;
  int vehicles_count = 50;
  std::optional<int> initial_lane_id;
  double duration = 40;  // policy steps, in seconds of env.time
  double ego_spacing = 2;
  double vehicles_density = 1;
  double collision_reward = -1;
  double right_lane_reward = 0.1;
  double high_speed_reward = 0.4;
  double lane_change_reward = 0;  // in highway-env's config but absent from its reward dict
  std::array<double, 2> reward_speed_range = {20, 30};
  bool normalize_reward = true;
  bool offroad_terminal = false;
  // highway-fast-v0 disables collision checks between uncontrolled vehicles.
  bool other_vehicles_check_collisions = true;
  ObservationConfig observation;
  ActionConfig action;

  int FramesPerPolicyStep() const { return simulation_frequency / policy_frequency; }
};

// "highway-v0" or "highway-fast-v0"; an error naming the preset otherwise.
random::Result<EnvConfig> PresetConfig(const std::string& name);

// Ok when the configuration is usable (within the bounds above and its keys
// consistent), else an error naming the first bad field, its value and what
// is expected, e.g. "duration = 1e+09: expected a number of seconds in
// (0, 3600]".
random::Result<void> ValidateConfig(const EnvConfig& config);

}  // namespace neuroaction::highway
