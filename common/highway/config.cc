#include "common/highway/config.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace neuroaction::highway {
namespace {

constexpr std::pair<Feature, const char*> kFeatureNames[] = {
    {Feature::kPresence, "presence"}, {Feature::kX, "x"},         {Feature::kY, "y"},
    {Feature::kVx, "vx"},             {Feature::kVy, "vy"},       {Feature::kHeading, "heading"},
    {Feature::kCosH, "cos_h"},        {Feature::kSinH, "sin_h"},  {Feature::kCosD, "cos_d"},
    {Feature::kSinD, "sin_d"},        {Feature::kLongOff, "long_off"}, {Feature::kLatOff, "lat_off"},
    {Feature::kAngOff, "ang_off"},
};

template <typename T>
std::string Describe(const char* field, T value, const char* expected) {
  std::ostringstream message;
  message << field << " = " << value << ": expected " << expected;
  return message.str();
}

// "an integer in [low, high]" (+ suffix), from the limits themselves.
std::string IntegerIn(int low, int high, const char* suffix = "") {
  std::ostringstream text;
  text << "an integer in [" << low << ", " << high << "]" << suffix;
  return text.str();
}

// "a number in (0, high]" (+ suffix).
std::string PositiveUpTo(double high, const char* what = "a number", const char* suffix = "") {
  std::ostringstream text;
  text << what << " in (0, " << high << "]" << suffix;
  return text.str();
}

template <typename T>
std::string Describe(const char* field, T value, const std::string& expected) {
  return Describe(field, value, expected.c_str());
}

}  // namespace

std::optional<Feature> FeatureFromName(const std::string& name) {
  for (const auto& [feature, feature_name] : kFeatureNames) {
    if (name == feature_name) return feature;
  }
  return std::nullopt;
}

const char* FeatureName(Feature feature) {
  for (const auto& [candidate, name] : kFeatureNames) {
    if (candidate == feature) return name;
  }
  return "?";
}

namespace {

// The first rule `config` breaks, or empty.
std::string FirstConfigError(const EnvConfig& config) {
  if (config.simulation_frequency < 1 || config.simulation_frequency > kMaxSimulationFrequency) {
    return Describe("simulation_frequency", config.simulation_frequency, IntegerIn(1, kMaxSimulationFrequency, " (Hz)"));
  }
  if (config.policy_frequency < 1 || config.policy_frequency > config.simulation_frequency) {
    return Describe("policy_frequency", config.policy_frequency, "an integer in [1, simulation_frequency] (Hz)");
  }
  if (config.simulation_frequency % config.policy_frequency != 0) {
    std::ostringstream message;
    message << "simulation_frequency = " << config.simulation_frequency << " is not a multiple of policy_frequency = "
            << config.policy_frequency << ": expected the policy period to be a whole number of simulation steps";
    return message.str();
  }
  if (config.lanes_count < 1 || config.lanes_count > kMaxLanesCount) {
    return Describe("lanes_count", config.lanes_count, IntegerIn(1, kMaxLanesCount));
  }
  if (config.vehicles_count < 0 || config.vehicles_count > kMaxVehiclesCount) {
    return Describe("vehicles_count", config.vehicles_count, IntegerIn(0, kMaxVehiclesCount));
  }
  if (config.initial_lane_id && (*config.initial_lane_id < 0 || *config.initial_lane_id >= config.lanes_count)) {
    return Describe("initial_lane_id", *config.initial_lane_id, "null or a lane id in 0..lanes_count-1");
  }
  if (!(config.duration > 0 && config.duration <= kMaxDuration)) {
    return Describe("duration", config.duration, PositiveUpTo(kMaxDuration, "a number of seconds"));
  }
  if (!(config.ego_spacing > 0 && config.ego_spacing <= kMaxSpacing)) {
    return Describe("ego_spacing", config.ego_spacing, PositiveUpTo(kMaxSpacing));
  }
  if (!(config.vehicles_density > 0 && config.vehicles_density <= kMaxSpacing)) {
    return Describe("vehicles_density", config.vehicles_density, PositiveUpTo(kMaxSpacing));
  }
  for (const auto& [name, weight] : {std::pair{"collision_reward", config.collision_reward},
                                     std::pair{"right_lane_reward", config.right_lane_reward},
                                     std::pair{"high_speed_reward", config.high_speed_reward},
                                     std::pair{"lane_change_reward", config.lane_change_reward}}) {
    if (!std::isfinite(weight)) return Describe(name, weight, "a finite number");
  }
  if (!std::isfinite(config.reward_speed_range[0]) || !std::isfinite(config.reward_speed_range[1]) ||
      !(config.reward_speed_range[1] > config.reward_speed_range[0])) {
    std::ostringstream message;
    message << "reward_speed_range = [" << config.reward_speed_range[0] << ", " << config.reward_speed_range[1]
            << "]: expected [low, high] with low < high";
    return message.str();
  }
  if (config.normalize_reward &&
      !(config.high_speed_reward + config.right_lane_reward > config.collision_reward)) {
    return "normalize_reward needs high_speed_reward + right_lane_reward > collision_reward";
  }
  const ObservationConfig& observation = config.observation;
  if (observation.vehicles_count < 1 || observation.vehicles_count > kMaxObservedVehicles) {
    return Describe("observation.vehicles_count", observation.vehicles_count,
                    IntegerIn(1, kMaxObservedVehicles, " (the ego row and the nearest others)"));
  }
  if (observation.features.empty()) return "observation.features is empty: expected at least one feature";
  if (observation.features.size() > static_cast<size_t>(kMaxFeatures)) {
    std::ostringstream message;
    message << "observation.features has " << observation.features.size() << " entries: expected at most "
            << kMaxFeatures;
    return message.str();
  }
  for (const auto* range : {&observation.x_range, &observation.y_range, &observation.vx_range, &observation.vy_range}) {
    if (*range && !(std::isfinite((*range)->low) && std::isfinite((*range)->high) && (*range)->high > (*range)->low)) {
      return "observation.features_range: every range must be [low, high] with low < high";
    }
  }
  const ActionConfig& action = config.action;
  if (!action.longitudinal && !action.lateral) {
    return "action: longitudinal and lateral are both false: expected at least one kind of meta-action";
  }
  if (action.target_speeds.empty()) return "action.target_speeds is empty: expected at least one speed";
  if (action.target_speeds.size() > static_cast<size_t>(kMaxTargetSpeeds)) {
    std::ostringstream message;
    message << "action.target_speeds has " << action.target_speeds.size() << " entries: expected at most "
            << kMaxTargetSpeeds;
    return message.str();
  }
  for (double speed : action.target_speeds) {
    if (!std::isfinite(speed)) return Describe("action.target_speeds", speed, "finite speeds");
  }
  if (action.target_speeds.size() > 1 && !(action.target_speeds.back() != action.target_speeds.front())) {
    return "action.target_speeds: first and last speed are equal: expected an increasing list";
  }
  return {};
}

}  // namespace

random::Result<EnvConfig> PresetConfig(const std::string& name) {
  EnvConfig config;
  if (name == "highway-v0") return config;
  if (name == "highway-fast-v0") {
    config.simulation_frequency = 5;
    config.lanes_count = 3;
    config.vehicles_count = 20;
    config.duration = 30;
    config.ego_spacing = 1.5;
    config.other_vehicles_check_collisions = false;
    return config;
  }
  return random::Result<EnvConfig>::Error("unknown preset '" + name + "': expected highway-v0 or highway-fast-v0");
}

random::Result<void> ValidateConfig(const EnvConfig& config) {
  std::string error = FirstConfigError(config);
  if (error.empty()) return {};
  return random::Result<void>::Error(std::move(error));
}

}  // namespace neuroaction::highway
