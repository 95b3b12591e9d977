// End-to-end tests of `neuroaction highway ...`: the real binary, real files.
#include <filesystem>
#include <string>

#include "common/io/file.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/highway/json_diff.h"
#include "tests/support/binary_test.h"

namespace neuroaction {
namespace {

using testing::CommandResult;

class HighwayCli : public testing::BinaryTest {
 protected:
  static std::string Output(const CommandResult& run) { return run.out + run.err; }
};

const std::string kGolden = std::string(NEUROACTION_TEST_DATA_DIR) + "/golden_libm/scenario_5.json.gz";

TEST_F(HighwayCli, ReplayWritesTheGoldenStepsBitForBit) {
  const CommandResult run = RunTool("highway replay --scenario " + kGolden + " --out " + Path("replay.json"));
  ASSERT_EQ(run.exit_code, 0) << Output(run);
  const nlohmann::json replay = nlohmann::json::parse(*io::ReadFile(Path("replay.json")));
  const nlohmann::json golden = nlohmann::json::parse(*io::ReadFile(kGolden));
  ASSERT_EQ(replay.size(), 1u);  // exactly {"steps": [...]}
  testing::JsonDiff diff;
  testing::DiffJson(golden["steps"], replay["steps"], "steps", 0.0, diff);
  EXPECT_EQ(diff.first_mismatch, "");
}

TEST_F(HighwayCli, ResetWritesTheGoldenInitialRecord) {
  const CommandResult run = RunTool("highway reset --seed 5 --out " + Path("initial.json"));
  ASSERT_EQ(run.exit_code, 0) << Output(run);
  nlohmann::json initial = nlohmann::json::parse(*io::ReadFile(Path("initial.json")));
  nlohmann::json golden = nlohmann::json::parse(*io::ReadFile(kGolden))["initial"];
  initial["info"].erase("action");
  golden["info"].erase("action");
  testing::JsonDiff diff;
  testing::DiffJson(golden, initial, "initial", 0.0, diff);
  EXPECT_EQ(diff.first_mismatch, "");
}

TEST_F(HighwayCli, ResetHonoursAConfigDict) {
  Write("config.json", R"({"lanes_count": 2, "vehicles_count": 7, "screen_width": 1200})");
  const CommandResult run = RunTool("highway reset --seed 1 --config " + Path("config.json") + " --out " + Path("initial.json"));
  ASSERT_EQ(run.exit_code, 0) << Output(run);
  const nlohmann::json initial = nlohmann::json::parse(*io::ReadFile(Path("initial.json")));
  EXPECT_EQ(initial["vehicles"].size(), 8u);
  EXPECT_EQ(initial["road"]["lanes"].size(), 2u);
}

TEST_F(HighwayCli, BenchPrintsOneJsonLineWithTheDocumentedKeys) {
  const CommandResult run = RunTool("highway bench --policy random --episodes 3 --seed 2 --threads 2");
  ASSERT_EQ(run.exit_code, 0) << Output(run);
  const nlohmann::json line = nlohmann::json::parse(run.out);
  for (const char* key : {"preset", "policy", "episodes", "threads", "policy_steps", "episodes_per_s",
                          "policy_steps_per_s", "sim_steps_per_s", "mean_episode_length", "crash_rate",
                          "wall_seconds"}) {
    EXPECT_TRUE(line.contains(key)) << key;
  }
  EXPECT_EQ(line["episodes"], 3);
  EXPECT_EQ(line["threads"], 2);
  EXPECT_GT(line["policy_steps"].get<int>(), 3);
  // Same seeds on one thread: the same episodes, hence the same step count.
  const nlohmann::json single = nlohmann::json::parse(RunTool("highway bench --policy random --episodes 3 --seed 2").out);
  EXPECT_EQ(single["policy_steps"], line["policy_steps"]);
}

TEST_F(HighwayCli, RenderWritesFramesAndAStrip) {
  const CommandResult run = RunTool("highway render --seed 0 --actions 1,3,3 --out " + Path("frames"));
  ASSERT_EQ(run.exit_code, 0) << Output(run);
  EXPECT_TRUE(std::filesystem::exists(Path("frames/frame_000.png")));
  EXPECT_TRUE(std::filesystem::exists(Path("frames/frame_003.png")));
  EXPECT_TRUE(std::filesystem::exists(Path("frames/strip.png")));
}

// Bad input: a clear message naming the field and the value, non-zero exit.
TEST_F(HighwayCli, UnknownPresetIsNamed) {
  const CommandResult run = RunTool("highway bench --preset highway-v9 --episodes 1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--preset=highway-v9: unknown preset"), std::string::npos) << Output(run);
}

TEST_F(HighwayCli, ZeroLanesIsNamed) {
  Write("config.json", R"({"lanes_count": 0})");
  const CommandResult run = RunTool("highway reset --seed 0 --config " + Path("config.json") + " --out " + Path("x.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("config.lanes_count: expected an integer in [1, 100], got 0"), std::string::npos) << Output(run);
}

TEST_F(HighwayCli, FrequenciesThatDoNotDivideAreNamed) {
  Write("config.json", R"({"simulation_frequency": 15, "policy_frequency": 4})");
  const CommandResult run = RunTool("highway reset --seed 0 --config " + Path("config.json") + " --out " + Path("x.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("simulation_frequency = 15 is not a multiple of policy_frequency = 4"), std::string::npos)
      << Output(run);
}

TEST_F(HighwayCli, UnknownConfigKeyIsRejected) {
  Write("config.json", R"({"lane_count": 3})");
  const CommandResult run = RunTool("highway reset --seed 0 --config " + Path("config.json") + " --out " + Path("x.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("config.lane_count: unknown highway-v0 config key"), std::string::npos) << Output(run);
}

TEST_F(HighwayCli, ActionOutsideTheRangeIsNamed) {
  const CommandResult run = RunTool("highway render --seed 0 --actions 1,7 --out " + Path("frames"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("'7' is not an action in 0..4"), std::string::npos) << Output(run);
  nlohmann::json scenario = nlohmann::json::parse(*io::ReadFile(kGolden));
  scenario["actions"][2] = 5;
  Write("bad_action.json", scenario.dump());
  const CommandResult replay = RunTool("highway replay --scenario " + Path("bad_action.json") + " --out " + Path("r.json"));
  EXPECT_NE(replay.exit_code, 0);
  EXPECT_NE(replay.err.find("actions[2]: expected an action in 0..4, got 5"), std::string::npos) << Output(replay);
}

TEST_F(HighwayCli, MalformedAndTruncatedScenariosAreRejected) {
  const std::string text = *io::ReadFile(kGolden);
  Write("truncated.json", text.substr(0, text.size() / 2));
  CommandResult run = RunTool("highway replay --scenario " + Path("truncated.json") + " --out " + Path("r.json"));
  EXPECT_NE(run.exit_code, 0);
  // The reader stops at the end of the input and says where that is.
  EXPECT_NE(run.err.find("truncated.json: line 1, column " + std::to_string(text.size() / 2 + 1) +
                         ": syntax error while parsing"),
            std::string::npos)
      << Output(run);

  nlohmann::json scenario = nlohmann::json::parse(text);
  scenario["initial"]["vehicles"][3]["position"] = "abc";
  Write("bad_position.json", scenario.dump());
  run = RunTool("highway replay --scenario " + Path("bad_position.json") + " --out " + Path("r.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("initial.vehicles[3].position: expected [x, y] (two numbers), got \"abc\""),
            std::string::npos)
      << Output(run);

  run = RunTool("highway replay --scenario " + Path("missing.json") + " --out " + Path("r.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("cannot open"), std::string::npos) << Output(run);
}

}  // namespace
}  // namespace neuroaction
