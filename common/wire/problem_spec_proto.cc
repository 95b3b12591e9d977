#include "common/wire/problem_spec_proto.h"

#include <cmath>
#include <optional>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/highway/config.h"
#include "common/policy/architecture.h"
#include "common/problem/objectives.h"

namespace neuroaction::wire {
namespace {

void SetRange(const highway::FeatureRange& range, v1::FeatureRange* out) {
  out->set_low(range.low);
  out->set_high(range.high);
}

absl::Status NotFinite(const std::string& field, double value) {
  return absl::InvalidArgumentError(absl::StrCat("problem.", field, " = ", value, ": expected a finite number"));
}

absl::Status CheckFinite(const std::string& field, double value) {
  return std::isfinite(value) ? absl::OkStatus() : NotFinite(field, value);
}

absl::StatusOr<std::optional<highway::FeatureRange>> RangeFromProto(const std::string& field, bool present,
                                                                    const v1::FeatureRange& range) {
  if (!present) return std::optional<highway::FeatureRange>();
  if (absl::Status s = CheckFinite(absl::StrCat(field, ".low"), range.low()); !s.ok()) return s;
  if (absl::Status s = CheckFinite(absl::StrCat(field, ".high"), range.high()); !s.ok()) return s;
  return std::optional<highway::FeatureRange>(highway::FeatureRange{range.low(), range.high()});
}

absl::Status Missing(const std::string& field) {
  return absl::InvalidArgumentError(
      absl::StrCat("problem.", field, " is missing: expected the whole problem spec, every sub-message set"));
}

absl::StatusOr<highway::ObservationConfig> ObservationFromProto(const v1::ObservationConfig& message) {
  highway::ObservationConfig observation;
  observation.vehicles_count = message.vehicles_count();
  observation.features.clear();
  for (int i = 0; i < message.features_size(); ++i) {
    std::optional<highway::Feature> feature = highway::FeatureFromName(message.features(i));
    if (!feature) {
      return absl::InvalidArgumentError(absl::StrCat("problem.env.observation.features[", i, "] = '",
                                                     message.features(i),
                                                     "': expected a highway-env Kinematics feature name"));
    }
    observation.features.push_back(*feature);
  }
  struct RangeField {
    const char* name;
    bool present;
    const v1::FeatureRange& range;
    std::optional<highway::FeatureRange>& target;
  };
  for (const RangeField& field : {
           RangeField{"env.observation.x_range", message.has_x_range(), message.x_range(), observation.x_range},
           RangeField{"env.observation.y_range", message.has_y_range(), message.y_range(), observation.y_range},
           RangeField{"env.observation.vx_range", message.has_vx_range(), message.vx_range(), observation.vx_range},
           RangeField{"env.observation.vy_range", message.has_vy_range(), message.vy_range(), observation.vy_range},
       }) {
    absl::StatusOr<std::optional<highway::FeatureRange>> range = RangeFromProto(field.name, field.present, field.range);
    if (!range.ok()) return range.status();
    field.target = *range;
  }
  observation.absolute = message.absolute();
  observation.normalize = message.normalize();
  observation.clip = message.clip();
  observation.see_behind = message.see_behind();
  observation.observe_intentions = message.observe_intentions();
  return observation;
}

absl::StatusOr<highway::EnvConfig> EnvFromProto(const v1::EnvConfig& message) {
  if (!message.has_observation()) return Missing("env.observation");
  if (!message.has_action()) return Missing("env.action");
  highway::EnvConfig env;
  env.simulation_frequency = message.simulation_frequency();
  env.policy_frequency = message.policy_frequency();
  env.lanes_count = message.lanes_count();
  env.vehicles_count = message.vehicles_count();
  if (message.has_initial_lane_id()) {
    env.initial_lane_id = message.initial_lane_id();
  } else {
    env.initial_lane_id.reset();
  }
  struct DoubleField {
    const char* name;
    double value;
    double& target;
  };
  for (const DoubleField& field : {
           DoubleField{"env.duration", message.duration(), env.duration},
           DoubleField{"env.ego_spacing", message.ego_spacing(), env.ego_spacing},
           DoubleField{"env.vehicles_density", message.vehicles_density(), env.vehicles_density},
           DoubleField{"env.collision_reward", message.collision_reward(), env.collision_reward},
           DoubleField{"env.right_lane_reward", message.right_lane_reward(), env.right_lane_reward},
           DoubleField{"env.high_speed_reward", message.high_speed_reward(), env.high_speed_reward},
           DoubleField{"env.lane_change_reward", message.lane_change_reward(), env.lane_change_reward},
       }) {
    if (absl::Status s = CheckFinite(field.name, field.value); !s.ok()) return s;
    field.target = field.value;
  }
  if (message.reward_speed_range_size() != 2) {
    return absl::InvalidArgumentError(absl::StrCat("problem.env.reward_speed_range has ",
                                                   message.reward_speed_range_size(),
                                                   " values: expected two, [low, high]"));
  }
  for (int i = 0; i < 2; ++i) {
    const double value = message.reward_speed_range(i);
    if (absl::Status s = CheckFinite(absl::StrCat("env.reward_speed_range[", i, "]"), value); !s.ok()) return s;
    env.reward_speed_range[static_cast<size_t>(i)] = value;
  }
  env.normalize_reward = message.normalize_reward();
  env.offroad_terminal = message.offroad_terminal();
  env.other_vehicles_check_collisions = message.other_vehicles_check_collisions();
  absl::StatusOr<highway::ObservationConfig> observation = ObservationFromProto(message.observation());
  if (!observation.ok()) return observation.status();
  env.observation = *std::move(observation);
  const v1::ActionConfig& action = message.action();
  env.action.target_speeds.clear();
  for (int i = 0; i < action.target_speeds_size(); ++i) {
    const double speed = action.target_speeds(i);
    if (absl::Status s = CheckFinite(absl::StrCat("env.action.target_speeds[", i, "]"), speed); !s.ok()) return s;
    env.action.target_speeds.push_back(speed);
  }
  env.action.longitudinal = action.longitudinal();
  env.action.lateral = action.lateral();
  return env;
}

}  // namespace

v1::ProblemSpec ProblemSpecToProto(const problem::ProblemSpec& spec) {
  v1::ProblemSpec message;
  v1::EnvConfig& env = *message.mutable_env();
  const highway::EnvConfig& config = spec.env;
  env.set_simulation_frequency(config.simulation_frequency);
  env.set_policy_frequency(config.policy_frequency);
  env.set_lanes_count(config.lanes_count);
  env.set_vehicles_count(config.vehicles_count);
  if (config.initial_lane_id) env.set_initial_lane_id(*config.initial_lane_id);
  env.set_duration(config.duration);
  env.set_ego_spacing(config.ego_spacing);
  env.set_vehicles_density(config.vehicles_density);
  env.set_collision_reward(config.collision_reward);
  env.set_right_lane_reward(config.right_lane_reward);
  env.set_high_speed_reward(config.high_speed_reward);
  env.set_lane_change_reward(config.lane_change_reward);
  for (double bound : config.reward_speed_range) env.add_reward_speed_range(bound);
  env.set_normalize_reward(config.normalize_reward);
  env.set_offroad_terminal(config.offroad_terminal);
  env.set_other_vehicles_check_collisions(config.other_vehicles_check_collisions);

  v1::ObservationConfig& observation = *env.mutable_observation();
  observation.set_vehicles_count(config.observation.vehicles_count);
  for (highway::Feature feature : config.observation.features) observation.add_features(highway::FeatureName(feature));
  // An unset range stays unset on the wire (highway-env's default applies).
  if (config.observation.x_range) SetRange(*config.observation.x_range, observation.mutable_x_range());
  if (config.observation.y_range) SetRange(*config.observation.y_range, observation.mutable_y_range());
  if (config.observation.vx_range) SetRange(*config.observation.vx_range, observation.mutable_vx_range());
  if (config.observation.vy_range) SetRange(*config.observation.vy_range, observation.mutable_vy_range());
  observation.set_absolute(config.observation.absolute);
  observation.set_normalize(config.observation.normalize);
  observation.set_clip(config.observation.clip);
  observation.set_see_behind(config.observation.see_behind);
  observation.set_observe_intentions(config.observation.observe_intentions);

  v1::ActionConfig& action = *env.mutable_action();
  for (double speed : config.action.target_speeds) action.add_target_speeds(speed);
  action.set_longitudinal(config.action.longitudinal);
  action.set_lateral(config.action.lateral);

  v1::PolicyArchitecture& architecture = *message.mutable_architecture();
  architecture.set_observation_size(spec.architecture.observation_size);
  for (int size : spec.architecture.hidden_sizes) architecture.add_hidden_sizes(size);
  architecture.set_activation(policy::ActivationName(spec.architecture.activation));
  architecture.set_action_count(spec.architecture.action_count);

  message.set_objective_scaling(problem::ObjectiveScalingName(spec.scaling));
  message.set_stochastic_actions(spec.stochastic_actions);
  return message;
}

absl::StatusOr<problem::ProblemSpec> ProblemSpecFromProto(const v1::ProblemSpec& message) {
  if (!message.has_env()) return Missing("env");
  if (!message.has_architecture()) return Missing("architecture");
  problem::ProblemSpec spec;
  absl::StatusOr<highway::EnvConfig> env = EnvFromProto(message.env());
  if (!env.ok()) return env.status();
  spec.env = *std::move(env);

  const v1::PolicyArchitecture& architecture = message.architecture();
  spec.architecture.observation_size = architecture.observation_size();
  spec.architecture.hidden_sizes.assign(architecture.hidden_sizes().begin(), architecture.hidden_sizes().end());
  absl::StatusOr<policy::Activation> activation = policy::ParseActivation(architecture.activation());
  if (!activation.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("problem.architecture.activation = '", architecture.activation(),
                                                   "': expected \"tanh\" or \"relu\""));
  }
  spec.architecture.activation = *activation;
  spec.architecture.action_count = architecture.action_count();

  absl::StatusOr<problem::ObjectiveScaling> scaling = problem::ParseObjectiveScaling(message.objective_scaling());
  if (!scaling.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("problem.objective_scaling = '", message.objective_scaling(),
                                                   "': expected \"raw\" or \"weighted\""));
  }
  spec.scaling = *scaling;
  spec.stochastic_actions = message.stochastic_actions();

  if (absl::Status status = problem::ValidateProblemSpec(spec); !status.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("problem: ", status.message()));
  }
  return spec;
}

}  // namespace neuroaction::wire
