// Runs the real neuroaction-coordinator binary, as a user or a script would.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"

namespace {

namespace fs = std::filesystem;

using neuroaction::testing::ReadText;

class CoordinatorBinaryTest : public neuroaction::testing::BinaryTest {
 protected:
  fs::path WriteConfig(const std::string& name, const std::string& text) const { return Write(name, text); }
  neuroaction::testing::CommandResult Run(const std::string& arguments) const {
    return RunBinary("neuroaction-coordinator", arguments);
  }
};

constexpr char kSmallRun[] = R"({"population": 10, "evaluations": 40, "seed": 3, "test_seeds": 5})";

TEST_F(CoordinatorBinaryTest, SameSeedGivesIdenticalFrontsWithOneAndTwoThreads) {
  const fs::path config = WriteConfig("small.json", kSmallRun);
  const neuroaction::testing::CommandResult one = Run("--config " + config.string() + " --out " + (dir_ / "one").string() + " --local-workers 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const neuroaction::testing::CommandResult two = Run("--config " + config.string() + " --out " + (dir_ / "two").string() + " --local-workers=2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const nlohmann::json a = nlohmann::json::parse(ReadText(dir_ / "one" / "summary.json"));
  const nlohmann::json b = nlohmann::json::parse(ReadText(dir_ / "two" / "summary.json"));
  ASSERT_FALSE(a["front_train"].empty());
  EXPECT_EQ(a["front_train"], b["front_train"]);
  EXPECT_EQ(a["front_test"], b["front_test"]);
  EXPECT_EQ(a["hv_train"], b["hv_train"]);
  EXPECT_EQ(a["hv_test"], b["hv_test"]);
  EXPECT_EQ(ReadText(dir_ / "one" / "front.csv"), ReadText(dir_ / "two" / "front.csv"));
  for (size_t i = 0; i < a["front_train"].size(); ++i) {
    const std::string policy = "policies/" + std::to_string(i) + ".safetensors";
    EXPECT_EQ(ReadText(dir_ / "one" / policy), ReadText(dir_ / "two" / policy)) << policy;
  }
}

TEST_F(CoordinatorBinaryTest, OutputDirectoryFollowsTheDocumentedContract) {
  const fs::path config = WriteConfig("small.json", kSmallRun);
  const fs::path out = dir_ / "out";
  const neuroaction::testing::CommandResult run = Run("--config " + config.string() + " --out " + out.string() + " --local-workers 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("generation 4/4"), std::string::npos) << run.err;

  const nlohmann::json summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  std::vector<std::string> keys;
  for (const auto& [key, value] : summary.items()) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"algorithm", "config", "evaluations", "front_test", "front_train",
                                            "generations", "hv_test", "hv_train", "objective_names", "population",
                                            "reference_point", "seed", "training_episodes", "wall_seconds"}));
  EXPECT_EQ(summary["algorithm"], "nsga2");
  EXPECT_EQ(summary["seed"], 3);
  EXPECT_EQ(summary["evaluations"], 40);
  EXPECT_EQ(summary["training_episodes"], 80);  // 40 evaluations x 2 episodes
  EXPECT_EQ(summary["generations"], 4);
  EXPECT_EQ(summary["population"], 10);
  EXPECT_EQ(summary["objective_names"], (nlohmann::json{"speed", "right_lane", "collision"}));
  EXPECT_EQ(summary["reference_point"], (nlohmann::json{0, 0, 1}));
  EXPECT_EQ(summary["config"]["test_seeds"], 5);
  EXPECT_EQ(summary["config"]["evaluations"], 40);
  const size_t front_size = summary["front_train"].size();
  ASSERT_GE(front_size, 1u);
  EXPECT_EQ(summary["front_test"].size(), front_size);
  EXPECT_GE(summary["hv_train"].get<double>(), 0.0);

  std::istringstream generations(ReadText(out / "generations.csv"));
  std::string line;
  std::getline(generations, line);
  EXPECT_EQ(line, "generation,evaluations,hv,front_size,seconds,episode_seeds");
  int rows = 0;
  while (std::getline(generations, line)) ++rows;
  EXPECT_EQ(rows, 4);

  std::istringstream front(ReadText(out / "front.csv"));
  std::getline(front, line);
  EXPECT_EQ(line, "id,train_speed,train_right_lane,train_collision,test_speed,test_right_lane,test_collision");
  rows = 0;
  while (std::getline(front, line)) ++rows;
  EXPECT_EQ(static_cast<size_t>(rows), front_size);

  for (size_t i = 0; i < front_size; ++i) {
    EXPECT_TRUE(fs::exists(out / "policies" / (std::to_string(i) + ".safetensors"))) << i;
  }
  const nlohmann::json layout = nlohmann::json::parse(ReadText(out / "layout.json"));
  EXPECT_EQ(layout["dimension"], 2053);

  // The recorded config reproduces the run.
  const fs::path again = WriteConfig("again.json", summary["config"].dump());
  const neuroaction::testing::CommandResult rerun = Run("--config " + again.string() + " --out " + (dir_ / "again").string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const nlohmann::json replay = nlohmann::json::parse(ReadText(dir_ / "again" / "summary.json"));
  EXPECT_EQ(replay["front_train"], summary["front_train"]);
}

TEST_F(CoordinatorBinaryTest, FlagsOverrideTheConfig) {
  const fs::path config = WriteConfig("small.json", kSmallRun);
  const neuroaction::testing::CommandResult run = Run("--config " + config.string() + " --out " + (dir_ / "out").string() +
                          " --population 6 --evaluations 12 --seed 8 --algorithm hype --local-workers 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadText(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["algorithm"], "hype");
  EXPECT_EQ(summary["seed"], 8);
  EXPECT_EQ(summary["population"], 6);
  EXPECT_EQ(summary["evaluations"], 12);
  EXPECT_EQ(summary["generations"], 2);
}

TEST_F(CoordinatorBinaryTest, BadConfigsFailWithAMessageNamingTheField) {
  struct Case {
    const char* config;  // nullptr: no --config
    const char* flags;
    const char* must_mention;
  };
  const Case cases[] = {
      {R"({"populaton": 10})", "", "populaton"},
      {R"({"population": 0})", "", "population"},
      {R"({"population": 10, "evaluations": 5})", "", "evaluations"},
      {R"({"algorithm": "nsga4"})", "", "nsga4"},
      {R"({"population": 10,)", "", "bad.json"},
      {nullptr, "--population=0", "population"},
      {nullptr, "--algorithm=spea2", "algorithm"},
  };
  for (const Case& c : cases) {
    std::string arguments = "--out " + (dir_ / "out").string() + " " + c.flags;
    if (c.config != nullptr) arguments += " --config " + WriteConfig("bad.json", c.config).string();
    const neuroaction::testing::CommandResult run = Run(arguments);
    EXPECT_NE(run.exit_code, 0) << arguments;
    EXPECT_NE(run.err.find(c.must_mention), std::string::npos) << arguments << "\nstderr: " << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json")) << arguments;
  }
  const neuroaction::testing::CommandResult missing = Run("--config " + (dir_ / "absent.json").string() + " --out " + (dir_ / "out").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("absent.json"), std::string::npos) << missing.err;
  const neuroaction::testing::CommandResult no_out = Run("");
  EXPECT_EQ(no_out.exit_code, 2) << "a usage error";
  EXPECT_NE(no_out.err.find("--out"), std::string::npos) << no_out.err;
  const neuroaction::testing::CommandResult bad_config = Run("--out " + (dir_ / "out").string() + " --population=0");
  EXPECT_EQ(bad_config.exit_code, 2) << "bad input: " << bad_config.err;
}

TEST_F(CoordinatorBinaryTest, HelpListsEveryFlagAsTypedWithItsDefaultAndExitsZero) {
  const neuroaction::testing::CommandResult help = Run("--help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  for (const char* entry : {"--config=\"\"", "--out=\"\"", "--local-workers=0", "--algorithm=(unset)", "--seed=(unset)",
                            "--evaluations=(unset)", "--population=(unset)"}) {
    EXPECT_NE(help.out.find(entry), std::string::npos) << entry << " missing from\n" << help.out;
  }
  const neuroaction::testing::CommandResult unknown = Run("--local-workerz=2");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown flag --local-workerz"), std::string::npos) << unknown.err;
}

}  // namespace
