// The env config field table: what it writes (the full highway-env dict),
// that parsing takes back what it writes, that its limits are the
// simulator's, and that docs/inputs.md shows the table as it is.
#include "common/scenario/env_config_fields.h"

#include <string>

#include "common/highway/config.h"
#include "common/io/file.h"
#include "common/scenario/config_json.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace neuroaction::scenario {
namespace {

using nlohmann::json;

std::string Error(const json& dict) {
  const absl::StatusOr<highway::EnvConfig> config = ParseEnvConfig(dict);
  EXPECT_FALSE(config.ok()) << dict.dump();
  return std::string(config.status().message());
}

TEST(EnvConfigFields, WritesHighwayV0sFullConfigDict) {
  // The dict EnvConfigToJson wrote before the table existed (summary.json's
  // env_config), key for key.
  const json expected = json::parse(R"({
    "action": {"lateral": true, "longitudinal": true, "target_speeds": [20.0, 25.0, 30.0],
               "type": "DiscreteMetaAction"},
    "collision_reward": -1.0, "controlled_vehicles": 1, "duration": 40.0, "ego_spacing": 2.0,
    "high_speed_reward": 0.4, "initial_lane_id": null, "lane_change_reward": 0.0, "lanes_count": 4,
    "manual_control": false, "normalize_reward": true,
    "observation": {"absolute": false, "clip": true, "features": ["presence", "x", "y", "vx", "vy"],
                    "features_range": null, "normalize": true, "observe_intentions": false, "order": "sorted",
                    "see_behind": false, "type": "Kinematics", "vehicles_count": 5},
    "offroad_terminal": false, "other_vehicles_type": "highway_env.vehicle.behavior.IDMVehicle",
    "policy_frequency": 1, "reward_speed_range": [20.0, 30.0], "right_lane_reward": 0.1,
    "simulation_frequency": 15, "vehicles_count": 50, "vehicles_density": 1.0})");
  EXPECT_EQ(EnvConfigToJson(highway::EnvConfig{}), expected);
}

TEST(EnvConfigFields, ParsingTakesBackWhatIsWritten) {
  highway::EnvConfig config;
  config.lanes_count = 3;
  config.initial_lane_id = 2;
  config.duration = 12.5;
  config.observation.vehicles_count = 7;
  config.observation.features = {highway::Feature::kPresence, highway::Feature::kCosH};
  config.observation.x_range = highway::FeatureRange{-50, 50};
  config.observation.see_behind = true;
  config.action.target_speeds = {10, 15};
  config.action.lateral = false;
  const json written = EnvConfigToJson(config);
  const absl::StatusOr<highway::EnvConfig> parsed = ParseEnvConfig(written);
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(EnvConfigToJson(*parsed), written);
}

TEST(EnvConfigFields, EveryKeyIsParsedAndEveryParsedKeyWrittenOrIgnored) {
  for (const EnvConfigField& field : EnvConfigFields()) {
    EXPECT_TRUE(static_cast<bool>(field.parse)) << field.key;
    EXPECT_FALSE(field.type.empty() || field.accepted.empty() || field.meaning.empty()) << field.key;
    // Only rendering keys and the two accepted-but-meaningless ones go unwritten.
    if (!field.write) {
      EXPECT_TRUE(field.accepted == "any (ignored)" || field.key == "observation.include_obstacles" ||
                  field.key == "neighbour_vehicles_connected_lanes")
          << field.key;
    }
  }
}

TEST(EnvConfigFields, LimitsAreTheSimulatorsAndNameTheKey) {
  EXPECT_EQ(Error({{"duration", 1e9}, {"vehicles_count", 0}}),
            "config.duration: expected a number in (0, 3600], got 1000000000.0");
  EXPECT_EQ(Error({{"simulation_frequency", 1001}}),
            "config.simulation_frequency: expected an integer in [1, 1000], got 1001");
  EXPECT_EQ(Error({{"lanes_count", 101}}), "config.lanes_count: expected an integer in [1, 100], got 101");
  EXPECT_EQ(Error({{"vehicles_count", 1001}}), "config.vehicles_count: expected an integer in [0, 1000], got 1001");
  EXPECT_EQ(Error({{"observation", {{"vehicles_count", 1e6}}}}),
            "config.observation.vehicles_count: expected an integer in [1, 1000], got 1000000.0");
  EXPECT_EQ(Error({{"policy_frequency", 2}, {"simulation_frequency", 3}}),
            "config: simulation_frequency = 3 is not a multiple of policy_frequency = 2: expected the policy period "
            "to be a whole number of simulation steps");
  // The bounds themselves are accepted.
  EXPECT_TRUE(ParseEnvConfig({{"duration", 3600}, {"simulation_frequency", 1000}, {"policy_frequency", 1000},
                              {"lanes_count", 100}, {"vehicles_count", 1000}, {"observation", {{"vehicles_count", 1000}}}})
                  .ok());
  // ValidateConfig holds a programmatic config to the same bounds.
  highway::EnvConfig config;
  config.duration = 3601;
  EXPECT_EQ(highway::ValidateConfig(config).error(), "duration = 3601: expected a number of seconds in (0, 3600]");
}

TEST(EnvConfigFields, UnknownKeysAreNamedWithTheirSection) {
  EXPECT_EQ(Error({{"lane_count", 3}}), "config.lane_count: unknown highway-v0 config key (value 3)");
  EXPECT_EQ(Error({{"observation", {{"rows", 3}}}}),
            "config.observation.rows: unknown Kinematics observation key (value 3)");
  EXPECT_EQ(Error({{"action", {{"type", "ContinuousAction"}}}}),
            "config.action.type: expected \"DiscreteMetaAction\" (the only action type supported), got "
            "\"ContinuousAction\"");
}

TEST(EnvConfigFields, DocsShowTheTableAsItIs) {
  const absl::StatusOr<std::string> docs = io::ReadFile(std::string(NEUROACTION_SOURCE_DIR) + "/docs/inputs.md");
  ASSERT_TRUE(docs.ok()) << docs.status();
  EXPECT_NE(docs->find(EnvConfigFieldsMarkdown()), std::string::npos)
      << "docs/inputs.md's env config table is out of date; it should read:\n"
      << EnvConfigFieldsMarkdown();
}

}  // namespace
}  // namespace neuroaction::scenario
