// Seed compatibility: Reset(seed) must draw highway-env's initial scene for
// the same integer seed, and episodes must be pure functions of the seed.
#include <string>
#include <vector>

#include "common/highway/env.h"
#include "common/io/file.h"
#include "common/scenario/json_fields.h"
#include "common/scenario/scene_json.h"
#include "gtest/gtest.h"
#include "tests/highway/json_diff.h"

namespace neuroaction {
namespace {

std::string ScenarioPath(int seed) {
  return std::string(NEUROACTION_TEST_DATA_DIR) + "/golden_libm/scenario_" + std::to_string(seed) + ".json.gz";
}

class ResetMatchesGolden : public ::testing::TestWithParam<int> {};

TEST_P(ResetMatchesGolden, InitialRecordIsBitIdentical) {
  absl::StatusOr<scenario::Scenario> scenario = scenario::LoadScenario(ScenarioPath(GetParam()));
  ASSERT_TRUE(scenario.ok()) << scenario.status();
  highway::Env env = highway::Env::Create(scenario->config).value();
  env.Reset(static_cast<uint64_t>(GetParam()));
  nlohmann::json expected = scenario->document["initial"];
  nlohmann::json actual = scenario::InitialRecord(env);
  // reset's info.action comes from the unseeded action space: not reproducible.
  expected["info"].erase("action");
  actual["info"].erase("action");
  testing::JsonDiff diff;
  testing::DiffJson(expected, actual, "initial", 0.0, diff);
  EXPECT_EQ(diff.first_mismatch, "");
}

INSTANTIATE_TEST_SUITE_P(Seeds, ResetMatchesGolden, ::testing::Range(0, 40));

std::vector<double> Trajectory(uint64_t seed, int steps) {
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  std::vector<double> values;
  for (float f : env.Reset(seed)) values.push_back(f);
  for (int t = 0; t < steps; ++t) {
    const highway::StepResult& result = env.Step(t % 5);
    for (float f : result.observation) values.push_back(f);
    values.push_back(result.reward);
    for (const highway::Vehicle& v : env.scene().vehicles) {
      values.push_back(v.x);
      values.push_back(v.y);
      values.push_back(v.speed);
    }
    if (result.terminated || result.truncated) break;
  }
  return values;
}

TEST(ResetDeterminism, SameSeedGivesIdenticalEpisodes) {
  EXPECT_EQ(Trajectory(7, 40), Trajectory(7, 40));
}

TEST(ResetDeterminism, DifferentSeedsGiveDifferentScenes) {
  EXPECT_NE(Trajectory(7, 3), Trajectory(8, 3));
}

TEST(ResetDeterminism, ResetAfterAnEpisodeEqualsAFreshEnv) {
  highway::Env reused = highway::Env::Create(highway::EnvConfig{}).value();
  reused.Reset(3);
  for (int t = 0; t < 10; ++t) reused.Step(3);
  reused.Reset(11);
  highway::Env fresh = highway::Env::Create(highway::EnvConfig{}).value();
  fresh.Reset(11);
  testing::JsonDiff diff;
  testing::DiffJson(scenario::InitialRecord(fresh), scenario::InitialRecord(reused), "initial", 0.0, diff);
  EXPECT_EQ(diff.first_mismatch, "");
}

TEST(EnvErrors, ActionOutOfRangeIsNamedBeforeStepping) {
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  env.Reset(0);
  EXPECT_TRUE(env.CheckAction(4).ok());
  EXPECT_EQ(env.CheckAction(5).error(), "action 5 is out of range: expected 0..4");
  EXPECT_EQ(env.CheckAction(-1).error(), "action -1 is out of range: expected 0..4");
  // Stepping with one anyway is a programming error, not a silent no-op.
  EXPECT_DEATH(env.Step(5), "Env::Step: action 5 is out of range: expected 0..4");
}

TEST(EnvErrors, AnInvalidConfigGivesNoEnv) {
  highway::EnvConfig config;
  config.lanes_count = 0;
  random::Result<highway::Env> env = highway::Env::Create(config);
  ASSERT_FALSE(env.ok());
  EXPECT_EQ(env.error(), "lanes_count = 0: expected an integer in [1, 100]");
  config.lanes_count = 4;
  config.policy_frequency = 4;
  EXPECT_EQ(highway::Env::Create(config).error(),
            "simulation_frequency = 15 is not a multiple of policy_frequency = 4: expected the policy period to be a "
            "whole number of simulation steps");
  config.policy_frequency = 1;
  config.duration = 1e9;
  config.vehicles_count = 0;
  EXPECT_EQ(highway::ValidateConfig(config).error(), "duration = 1e+09: expected a number of seconds in (0, 3600]");
}

TEST(FastPreset, HasHighwayFastV0Settings) {
  const random::Result<highway::EnvConfig> config = highway::PresetConfig("highway-fast-v0");
  ASSERT_TRUE(config.ok());
  highway::Env env = highway::Env::Create(config.value()).value();
  env.Reset(0);
  EXPECT_EQ(env.scene().vehicles.size(), 21u);
  EXPECT_EQ(env.road().lanes_count(), 3);
  EXPECT_EQ(config.value().FramesPerPolicyStep(), 5);
  EXPECT_FALSE(env.scene().vehicles[1].check_collisions);
  EXPECT_TRUE(env.scene().vehicles[0].check_collisions);
  int steps = 0;
  while (true) {
    const highway::StepResult& result = env.Step(1);
    ++steps;
    if (result.terminated || result.truncated) break;
  }
  EXPECT_LE(steps, 30);
  EXPECT_EQ(highway::PresetConfig("highway-v9").error(),
            "unknown preset 'highway-v9': expected highway-v0 or highway-fast-v0");
}

}  // namespace
}  // namespace neuroaction
