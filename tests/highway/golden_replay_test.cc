// Fidelity against the real highway-env: replaying each recorded scenario from
// its `initial` scene must reproduce every recorded step.
#include <string>

#include "common/highway/env.h"
#include "common/scenario/scene_json.h"
#include "gtest/gtest.h"
#include "tests/highway/json_diff.h"

namespace neuroaction {
namespace {

std::string ScenarioPath(const std::string& set, int seed) {
  return std::string(NEUROACTION_TEST_DATA_DIR) + "/" + set + "/scenario_" + std::to_string(seed) + ".json.gz";
}

class GoldenLibmReplay : public ::testing::TestWithParam<int> {};

// golden_libm: numpy's transcendental functions equal glibc's, so the port
// must agree bit for bit: every position, heading, speed, lane, flag,
// float32 observation, reward component, terminated/truncated.
TEST_P(GoldenLibmReplay, EveryStepIsBitIdentical) {
  absl::StatusOr<scenario::Scenario> scenario = scenario::LoadScenario(ScenarioPath("golden_libm", GetParam()));
  ASSERT_TRUE(scenario.ok()) << scenario.status();
  absl::StatusOr<nlohmann::json> replay = scenario::Replay(*scenario);
  ASSERT_TRUE(replay.ok()) << replay.status();
  const nlohmann::json& expected = scenario->document["steps"];
  ASSERT_EQ((*replay)["steps"].size(), expected.size());
  testing::JsonDiff diff;
  testing::DiffJson(expected, (*replay)["steps"], "steps", 0.0, diff);
  EXPECT_EQ(diff.first_mismatch, "") << "max deviation " << diff.max_abs_deviation << " at " << diff.max_deviation_path;
}

INSTANTIATE_TEST_SUITE_P(Seeds, GoldenLibmReplay, ::testing::Range(0, 40));

// golden: numpy's default SIMD kernels differ from glibc by 1-3 ulp, so the
// trajectories drift by up to a few 1e-13; discrete outcomes must not differ.
class GoldenDefaultReplay : public ::testing::TestWithParam<int> {};

TEST_P(GoldenDefaultReplay, MatchesWithinRoundingAndSameDiscreteOutcomes) {
  absl::StatusOr<scenario::Scenario> scenario = scenario::LoadScenario(ScenarioPath("golden", GetParam()));
  ASSERT_TRUE(scenario.ok()) << scenario.status();
  absl::StatusOr<nlohmann::json> replay = scenario::Replay(*scenario);
  ASSERT_TRUE(replay.ok()) << replay.status();
  testing::JsonDiff diff;
  testing::DiffJson(scenario->document["steps"], (*replay)["steps"], "steps", 1e-9, diff);
  EXPECT_EQ(diff.first_mismatch, "");
  std::printf("golden seed %d: max abs deviation %.3g at %s\n", GetParam(), diff.max_abs_deviation,
              diff.max_deviation_path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Seeds, GoldenDefaultReplay, ::testing::Range(0, 40));

// The sub-step files record every vehicle after each of the 15 Road.step calls.
class GoldenSubsteps : public ::testing::TestWithParam<int> {};

struct SubstepRecorder {
  nlohmann::json records = nlohmann::json::array();
  static void Record(void* context, const highway::Scene& scene, int frame) {
    auto* self = static_cast<SubstepRecorder*>(context);
    nlohmann::json vehicles = nlohmann::json::array();
    for (const highway::Vehicle& v : scene.vehicles) vehicles.push_back(scenario::VehicleStepRecord(v));
    self->records.push_back({{"sim_step", scene.steps - 1}, {"frame", frame}, {"vehicles", vehicles}});
  }
};

TEST_P(GoldenSubsteps, EverySubstepIsBitIdentical) {
  absl::StatusOr<scenario::Scenario> scenario =
      scenario::LoadScenario(ScenarioPath("golden_substep_libm", GetParam()));
  ASSERT_TRUE(scenario.ok()) << scenario.status();
  highway::Env env = highway::Env::Create(scenario->config).value();
  env.LoadScene(scenario->initial);
  const nlohmann::json& steps = scenario->document["steps"];
  for (size_t t = 0; t < steps.size(); ++t) {
    SubstepRecorder recorder;
    env.SetSubstepObserver(&SubstepRecorder::Record, &recorder);
    env.Step(scenario->actions[t]);
    testing::JsonDiff diff;
    testing::DiffJson(steps[t]["substeps"], recorder.records, "steps[" + std::to_string(t) + "].substeps", 0.0, diff);
    ASSERT_EQ(diff.first_mismatch, "");
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, GoldenSubsteps, ::testing::Range(0, 10));

}  // namespace
}  // namespace neuroaction
