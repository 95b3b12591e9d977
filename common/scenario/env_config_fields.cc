#include "common/scenario/env_config_fields.h"

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "common/io/excerpt.h"

namespace neuroaction::scenario {
namespace {

using highway::EnvConfig;
using nlohmann::json;

constexpr char kIdmVehicle[] = "highway_env.vehicle.behavior.IDMVehicle";
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

std::string Closed(int low, int high) { return absl::StrCat("[", low, ", ", high, "]"); }

// Each builder below makes one entry; `get` is a generic lambda returning a
// reference to the member, so the same accessor serves parse and write.

template <typename Get>
EnvConfigField IntegerField(std::string key, Get get, int low, int high, std::string meaning,
                            std::string accepted_suffix = "") {
  EnvConfigField field{std::move(key), "integer", Closed(low, high) + accepted_suffix, std::move(meaning), {}, {}};
  const std::string expected = "an integer in " + Closed(low, high);
  field.parse = [get, low, high, expected](const Field& value, EnvConfig& config) -> absl::Status {
    absl::StatusOr<int64_t> n = value.Integer();
    if (!n.ok() || *n < low || *n > high) return value.Error(expected);
    get(config) = static_cast<int>(*n);
    return absl::OkStatus();
  };
  field.write = [get](const EnvConfig& config) { return json(get(config)); };
  return field;
}

// A finite number; with `high` finite, one in (0, high].
template <typename Get>
EnvConfigField NumberField(std::string key, Get get, double high, std::string meaning) {
  const bool bounded = std::isfinite(high);
  const std::string accepted = bounded ? absl::StrCat("(0, ", high, "]") : "finite";
  EnvConfigField field{std::move(key), "number", accepted, std::move(meaning), {}, {}};
  const std::string expected = bounded ? "a number in " + accepted : "a finite number";
  field.parse = [get, bounded, high, expected](const Field& value, EnvConfig& config) -> absl::Status {
    absl::StatusOr<double> number = value.Number();
    if (!number.ok() || (bounded && !(*number > 0 && *number <= high))) return value.Error(expected);
    get(config) = *number;
    return absl::OkStatus();
  };
  field.write = [get](const EnvConfig& config) { return json(get(config)); };
  return field;
}

template <typename Get>
EnvConfigField BooleanField(std::string key, Get get, std::string meaning) {
  EnvConfigField field{std::move(key), "boolean", "true, false", std::move(meaning), {}, {}};
  field.parse = [get](const Field& value, EnvConfig& config) -> absl::Status {
    absl::StatusOr<bool> flag = value.Boolean();
    if (!flag.ok()) return flag.status();
    get(config) = *flag;
    return absl::OkStatus();
  };
  field.write = [get](const EnvConfig& config) { return json(get(config)); };
  return field;
}

// A key highway-v0 has but that takes one value here; `written` says
// whether the full dict carries it.
EnvConfigField FixedField(std::string key, json value, std::string expected, std::string meaning,
                          bool written = true) {
  const std::string type = value.is_string() ? "string" : value.is_boolean() ? "boolean" : "integer";
  EnvConfigField field{std::move(key), type, value.dump(), std::move(meaning), {}, {}};
  field.parse = [value, expected](const Field& given, EnvConfig&) -> absl::Status {
    if (given.value != value) return given.Error(expected);
    return absl::OkStatus();
  };
  if (written) field.write = [value](const EnvConfig&) { return value; };
  return field;
}

// Rendering and interactive keys: any value, ignored, not written.
EnvConfigField IgnoredField(std::string key) {
  EnvConfigField field{std::move(key), "any", "any (ignored)", "rendering only", {}, {}};
  field.parse = [](const Field&, EnvConfig&) { return absl::OkStatus(); };
  return field;
}

absl::Status ParseRange(const Field& field, highway::FeatureRange& range) {
  if (absl::Status s = field.ExpectArray(2); !s.ok()) return field.Error("[low, high]");
  absl::StatusOr<double> low = field.Element(0)->Number();
  absl::StatusOr<double> high = field.Element(1)->Number();
  if (!low.ok() || !high.ok() || !(*low < *high)) return field.Error("[low, high] numbers with low < high");
  range = {*low, *high};
  return absl::OkStatus();
}

EnvConfigField SectionField(std::string key, std::string meaning) {
  const std::string prefix = key + ".";
  EnvConfigField field{std::move(key), "object", "the keys " + prefix + "* below", std::move(meaning), {}, {}};
  field.parse = [prefix](const Field& value, EnvConfig& config) { return ParseEnvConfigSection(value, prefix, config); };
  field.write = [prefix](const EnvConfig& config) { return WriteEnvConfigSection(config, prefix); };
  return field;
}

EnvConfigField Features() {
  EnvConfigField field{"observation.features", "list of strings",
                       absl::StrCat("1 to ", highway::kMaxFeatures,
                                    " of presence, x, y, vx, vy, heading, cos_h, sin_h, cos_d, sin_d, long_off, "
                                    "lat_off, ang_off"),
                       "the columns of the observation",
                       {},
                       {}};
  field.parse = [](const Field& value, EnvConfig& config) -> absl::Status {
    if (absl::Status s = value.ExpectArray(); !s.ok()) return s;
    if (value.value.empty() || value.value.size() > static_cast<size_t>(highway::kMaxFeatures)) {
      return value.Error(absl::StrCat("a list of 1 to ", highway::kMaxFeatures, " features"));
    }
    config.observation.features.clear();
    for (size_t i = 0; i < value.value.size(); ++i) {
      const Field element = *value.Element(i);
      absl::StatusOr<std::string> name = element.String();
      const auto feature = name.ok() ? highway::FeatureFromName(*name) : std::nullopt;
      if (!feature) {
        return element.Error(
            "a Kinematics feature: presence, x, y, vx, vy, heading, cos_h, sin_h, cos_d, sin_d, long_off, lat_off, "
            "ang_off");
      }
      config.observation.features.push_back(*feature);
    }
    return absl::OkStatus();
  };
  field.write = [](const EnvConfig& config) {
    json features = json::array();
    for (highway::Feature f : config.observation.features) features.push_back(highway::FeatureName(f));
    return features;
  };
  return field;
}

using RangeMember = std::optional<highway::FeatureRange> highway::ObservationConfig::*;
constexpr std::pair<const char*, RangeMember> kNamedRanges[] = {
    {"x", &highway::ObservationConfig::x_range},
    {"y", &highway::ObservationConfig::y_range},
    {"vx", &highway::ObservationConfig::vx_range},
    {"vy", &highway::ObservationConfig::vy_range},
};

EnvConfigField FeaturesRange() {
  EnvConfigField field{"observation.features_range", "null or object",
                       "{x, y, vx, vy: [low, high] with low < high}, each optional",
                       "normalisation ranges; unset: highway-env's (x: +-5 MAX_SPEED, y: +-lane width x lanes, "
                       "vx/vy: +-2 MAX_SPEED)",
                       {},
                       {}};
  field.parse = [](const Field& value, EnvConfig& config) -> absl::Status {
    if (value.value.is_null()) return absl::OkStatus();
    if (absl::Status s = value.ExpectObject(); !s.ok()) return s;
    for (const auto& [name, range] : value.value.items()) {
      const Field range_field{range, absl::StrCat(value.path, ".", name)};
      std::optional<highway::FeatureRange>* target = nullptr;
      for (const auto& [candidate, member] : kNamedRanges) {
        if (name == candidate) target = &(config.observation.*member);
      }
      if (target == nullptr) {
        return absl::InvalidArgumentError(absl::StrCat(range_field.path, ": unsupported normalisation range for '",
                                                       io::Excerpt(name), "': expected one of x, y, vx, vy"));
      }
      highway::FeatureRange parsed;
      if (absl::Status s = ParseRange(range_field, parsed); !s.ok()) return s;
      *target = parsed;
    }
    return absl::OkStatus();
  };
  field.write = [](const EnvConfig& config) {
    json ranges = json::object();
    for (const auto& [name, member] : kNamedRanges) {
      const std::optional<highway::FeatureRange>& range = config.observation.*member;
      if (range) ranges[name] = {range->low, range->high};
    }
    return ranges.empty() ? json(nullptr) : ranges;
  };
  return field;
}

EnvConfigField TargetSpeeds() {
  EnvConfigField field{"action.target_speeds", "null or list of numbers",
                       absl::StrCat("1 to ", highway::kMaxTargetSpeeds, " finite speeds, first != last"),
                       "MDPVehicle's target speeds (m/s); null keeps the default", {}, {}};
  field.parse = [](const Field& value, EnvConfig& config) -> absl::Status {
    if (value.value.is_null()) return absl::OkStatus();
    if (absl::Status s = value.ExpectArray(); !s.ok() || value.value.empty() ||
                                              value.value.size() > static_cast<size_t>(highway::kMaxTargetSpeeds)) {
      return value.Error(absl::StrCat("a list of 1 to ", highway::kMaxTargetSpeeds, " speeds"));
    }
    config.action.target_speeds.clear();
    for (size_t i = 0; i < value.value.size(); ++i) {
      absl::StatusOr<double> speed = value.Element(i)->Number();
      if (!speed.ok()) return speed.status();
      config.action.target_speeds.push_back(*speed);
    }
    return absl::OkStatus();
  };
  field.write = [](const EnvConfig& config) { return json(config.action.target_speeds); };
  return field;
}

EnvConfigField InitialLaneId() {
  EnvConfigField field{"initial_lane_id", "null or integer", "null, or [0, lanes_count - 1]",
                       "the ego's lane; null: drawn at reset", {}, {}};
  field.parse = [](const Field& value, EnvConfig& config) -> absl::Status {
    if (value.value.is_null()) {
      config.initial_lane_id.reset();
      return absl::OkStatus();
    }
    absl::StatusOr<int64_t> lane = value.Integer();
    if (!lane.ok() || *lane < 0 || *lane >= highway::kMaxLanesCount) {
      return value.Error("null or a lane id in [0, lanes_count - 1]");
    }
    config.initial_lane_id = static_cast<int>(*lane);
    return absl::OkStatus();
  };
  field.write = [](const EnvConfig& config) {
    return config.initial_lane_id ? json(*config.initial_lane_id) : json(nullptr);
  };
  return field;
}

EnvConfigField RewardSpeedRange() {
  EnvConfigField field{"reward_speed_range", "[low, high]", "finite numbers, low < high",
                       "forward speeds mapped to high_speed_reward 0 and 1", {}, {}};
  field.parse = [](const Field& value, EnvConfig& config) -> absl::Status {
    highway::FeatureRange range;
    if (absl::Status s = ParseRange(value, range); !s.ok()) return s;
    config.reward_speed_range = {range.low, range.high};
    return absl::OkStatus();
  };
  field.write = [](const EnvConfig& config) { return json(config.reward_speed_range); };
  return field;
}

std::vector<EnvConfigField> MakeFields() {
  using highway::kMaxDuration;
  using highway::kMaxSpacing;
  std::vector<EnvConfigField> fields;
  fields.push_back(SectionField("observation", "the Kinematics observation"));
  fields.push_back(FixedField("observation.type", "Kinematics", "\"Kinematics\" (the only observation supported)",
                              "observation class"));
  fields.push_back(IntegerField(
      "observation.vehicles_count", [](auto& c) -> auto& { return c.observation.vehicles_count; }, 1,
      highway::kMaxObservedVehicles, "rows: the ego and the nearest others"));
  fields.push_back(Features());
  fields.push_back(FeaturesRange());
  fields.push_back(BooleanField(
      "observation.absolute", [](auto& c) -> auto& { return c.observation.absolute; },
      "other vehicles in absolute rather than ego-relative coordinates"));
  fields.push_back(FixedField("observation.order", "sorted", "\"sorted\" (\"shuffled\" is not supported)",
                              "others ordered by distance"));
  fields.push_back(BooleanField(
      "observation.normalize", [](auto& c) -> auto& { return c.observation.normalize; },
      "features mapped from features_range to [-1, 1]"));
  fields.push_back(BooleanField(
      "observation.clip", [](auto& c) -> auto& { return c.observation.clip; }, "normalised features clipped to [-1, 1]"));
  fields.push_back(BooleanField(
      "observation.see_behind", [](auto& c) -> auto& { return c.observation.see_behind; },
      "vehicles behind the ego observed too"));
  fields.push_back(BooleanField(
      "observation.observe_intentions", [](auto& c) -> auto& { return c.observation.observe_intentions; },
      "destination features of the others"));
  fields.push_back(EnvConfigField{"observation.include_obstacles", "boolean", "true, false (ignored)",
                                  "highway-v0 has no obstacles, so it changes nothing",
                                  [](const Field& value, EnvConfig&) { return value.Boolean().status(); },
                                  {}});

  fields.push_back(SectionField("action", "the DiscreteMetaAction action space"));
  fields.push_back(FixedField("action.type", "DiscreteMetaAction",
                              "\"DiscreteMetaAction\" (the only action type supported)", "action class"));
  fields.push_back(TargetSpeeds());
  fields.push_back(BooleanField(
      "action.longitudinal", [](auto& c) -> auto& { return c.action.longitudinal; }, "FASTER and SLOWER available"));
  fields.push_back(BooleanField(
      "action.lateral", [](auto& c) -> auto& { return c.action.lateral; }, "LANE_LEFT and LANE_RIGHT available"));

  fields.push_back(IntegerField(
      "simulation_frequency", [](auto& c) -> auto& { return c.simulation_frequency; }, 1,
      highway::kMaxSimulationFrequency, "simulation steps per second (Hz)"));
  fields.push_back(IntegerField(
      "policy_frequency", [](auto& c) -> auto& { return c.policy_frequency; }, 1, highway::kMaxSimulationFrequency,
      "policy steps per second (Hz)", ", dividing simulation_frequency"));
  fields.push_back(FixedField("other_vehicles_type", kIdmVehicle, absl::StrCat("\"", kIdmVehicle, "\""),
                              "class of the other vehicles"));
  for (const char* key : {"screen_width", "screen_height", "centering_position", "scaling", "show_trajectories",
                          "render_agent", "offscreen_rendering", "real_time_rendering"}) {
    fields.push_back(IgnoredField(key));
  }
  fields.push_back(FixedField("manual_control", false, "false (true is not supported)", "keyboard control"));
  fields.push_back(IntegerField(
      "lanes_count", [](auto& c) -> auto& { return c.lanes_count; }, 1, highway::kMaxLanesCount, "lanes of the road"));
  fields.push_back(IntegerField(
      "vehicles_count", [](auto& c) -> auto& { return c.vehicles_count; }, 0, highway::kMaxVehiclesCount,
      "other vehicles placed at reset"));
  fields.push_back(FixedField("controlled_vehicles", 1, "1 (one controlled vehicle is supported)",
                              "vehicles the policy drives"));
  fields.push_back(InitialLaneId());
  fields.push_back(NumberField(
      "duration", [](auto& c) -> auto& { return c.duration; }, kMaxDuration,
      "episode length in seconds of env.time (truncated after)"));
  fields.push_back(NumberField(
      "ego_spacing", [](auto& c) -> auto& { return c.ego_spacing; }, kMaxSpacing, "gap before the ego at reset"));
  fields.push_back(NumberField(
      "vehicles_density", [](auto& c) -> auto& { return c.vehicles_density; }, kMaxSpacing,
      "traffic density (inverse spacing) at reset"));
  fields.push_back(NumberField(
      "collision_reward", [](auto& c) -> auto& { return c.collision_reward; }, kUnbounded, "weight of a crash"));
  fields.push_back(NumberField(
      "right_lane_reward", [](auto& c) -> auto& { return c.right_lane_reward; }, kUnbounded,
      "weight of driving on the right"));
  fields.push_back(NumberField(
      "high_speed_reward", [](auto& c) -> auto& { return c.high_speed_reward; }, kUnbounded, "weight of speed"));
  fields.push_back(NumberField(
      "lane_change_reward", [](auto& c) -> auto& { return c.lane_change_reward; }, kUnbounded,
      "in highway-env's config, absent from its reward"));
  fields.push_back(RewardSpeedRange());
  fields.push_back(BooleanField(
      "normalize_reward", [](auto& c) -> auto& { return c.normalize_reward; }, "scalar reward mapped to [0, 1]"));
  fields.push_back(BooleanField(
      "offroad_terminal", [](auto& c) -> auto& { return c.offroad_terminal; }, "leaving the road ends the episode"));
  fields.push_back(FixedField("neighbour_vehicles_connected_lanes", false, "false (true is not supported)",
                              "neighbours searched on connected lanes", /*written=*/false));
  return fields;
}

// The key's name inside its section, or empty if it belongs to another.
absl::string_view NameIn(const std::string& key, const std::string& prefix) {
  if (!absl::StartsWith(key, prefix)) return {};
  const absl::string_view name = absl::string_view(key).substr(prefix.size());
  return absl::StrContains(name, '.') ? absl::string_view() : name;
}

const EnvConfigField* Find(const std::string& key) {
  for (const EnvConfigField& field : EnvConfigFields()) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

std::string UnknownKeyNoun(const std::string& prefix) {
  if (prefix == "observation.") return "Kinematics observation key";
  if (prefix == "action.") return "DiscreteMetaAction key";
  return "highway-v0 config key";
}

}  // namespace

const std::vector<EnvConfigField>& EnvConfigFields() {
  static const std::vector<EnvConfigField>* const fields = new std::vector<EnvConfigField>(MakeFields());
  return *fields;
}

absl::Status ParseEnvConfigSection(const Field& dict, const std::string& prefix, EnvConfig& config) {
  if (absl::Status s = dict.ExpectObject(); !s.ok()) return s;
  for (const auto& [key, value] : dict.value.items()) {
    const Field field{value, absl::StrCat(dict.path, ".", io::Excerpt(key))};
    const EnvConfigField* entry = Find(prefix + key);
    if (entry == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(field.path, ": unknown ", UnknownKeyNoun(prefix), " (value ", Abbreviate(value), ")"));
    }
    if (absl::Status s = entry->parse(field, config); !s.ok()) return s;
  }
  return absl::OkStatus();
}

json WriteEnvConfigSection(const EnvConfig& config, const std::string& prefix) {
  json dict = json::object();
  for (const EnvConfigField& field : EnvConfigFields()) {
    const absl::string_view name = NameIn(field.key, prefix);
    if (!name.empty() && field.write) dict[std::string(name)] = field.write(config);
  }
  return dict;
}

std::string EnvConfigFieldsMarkdown() {
  const EnvConfig defaults;
  std::string table = "| key | type | accepted | default (highway-v0) | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const EnvConfigField& field : EnvConfigFields()) {
    const std::string default_text =
        field.type == "object" ? "" : field.write ? absl::StrCat("`", field.write(defaults).dump(), "`") : "";
    absl::StrAppend(&table, "| `", field.key, "` | ", field.type, " | ", absl::StrReplaceAll(field.accepted, {{"|", "\\|"}}),
                    " | ", default_text, " | ", field.meaning, " |\n");
  }
  return table;
}

}  // namespace neuroaction::scenario
