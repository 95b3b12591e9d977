// `neuroaction experiment`: the smoke suite end to end through the real tool.
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::CommandResult;
using neuroaction::testing::ReadText;

class ExperimentCliTest : public neuroaction::testing::BinaryTest {};

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines = absl::StrSplit(text, '\n', absl::SkipEmpty());
  return lines;
}

int CountContaining(const std::vector<std::string>& lines, const std::string& needle) {
  int count = 0;
  for (const std::string& line : lines) count += line.find(needle) != std::string::npos;
  return count;
}

TEST_F(ExperimentCliTest, SmokeSuiteWritesTheDocumentedLayoutAndRerunsSkipCompleteRuns) {
  const std::string out = Path("smoke");
  const CommandResult first = RunTool("experiment --suite smoke --out " + out + " --local-workers 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, "");  // stdout stays free for scripts
  const std::vector<std::string> lines = Lines(first.err);
  // One progress line per finished run, numbered, with the suite's ETA.
  EXPECT_EQ(CountContaining(lines, " done in "), 6) << first.err;
  EXPECT_EQ(CountContaining(lines, "eta "), 6);
  EXPECT_EQ(CountContaining(lines, "[6/6] baseline/morl-pg/seed-1 done in"), 1) << first.err;
  EXPECT_EQ(CountContaining(lines, "generation 1/"), 0);  // the runs' own lines are not shown

  const nlohmann::json suite = nlohmann::json::parse(ReadText(fs::path(out) / "suite.json"));
  EXPECT_EQ(suite["name"], "smoke");
  EXPECT_EQ(suite["runs"], 2);
  ASSERT_EQ(suite["algorithms"].size(), 2u);
  EXPECT_EQ(suite["baseline"]["method"], "morl-pg");

  int64_t moea_episodes = 0;
  for (const std::string run : {"runs/nsga2", "runs/moead", "baseline/morl-pg"}) {
    for (int k = 0; k < 2; ++k) {
      const fs::path directory = fs::path(out) / run / ("seed-" + std::to_string(k));
      const nlohmann::json summary = nlohmann::json::parse(ReadText(directory / "summary.json"));
      EXPECT_EQ(summary["seed"], k) << directory;
      for (const char* file : {"generations.csv", "front.csv", "layout.json"}) {
        EXPECT_TRUE(fs::exists(directory / file)) << directory / file;
      }
      ASSERT_FALSE(summary["front_test"].empty()) << directory;
      for (size_t i = 0; i < summary["front_test"].size(); ++i) {
        EXPECT_TRUE(fs::exists(directory / "policies" / (std::to_string(i) + ".safetensors"))) << directory;
      }
      EXPECT_EQ(Lines(ReadText(directory / "front.csv")).size(), summary["front_test"].size() + 1);
      if (run == "runs/nsga2") moea_episodes = summary["training_episodes"];
      if (run == "baseline/morl-pg") {
        // Equal sample cost, recorded.
        EXPECT_EQ(summary["training_episodes"], moea_episodes);
        EXPECT_EQ(summary["baseline"]["total_episodes"], moea_episodes);
        EXPECT_EQ(summary["config"]["policy"]["activation"], "relu");
      }
    }
  }
  EXPECT_EQ(moea_episodes, 48);

  const std::string summary_before = ReadText(fs::path(out) / "runs/moead/seed-1/summary.json");
  const CommandResult second = RunTool("experiment --suite smoke --out " + out + " --local-workers 2");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(CountContaining(Lines(second.err), "complete, skipped"), 6) << second.err;
  EXPECT_EQ(CountContaining(Lines(second.err), " done in "), 0);
  EXPECT_EQ(ReadText(fs::path(out) / "runs/moead/seed-1/summary.json"), summary_before);
}

TEST_F(ExperimentCliTest, BadSuitesExitWithUsageErrors) {
  const std::string bad = Write("bad.json", R"({"runs": 1, "algorithms": ["nsga9"]})");
  const CommandResult result = RunTool("experiment --suite " + bad + " --out " + Path("out"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("algorithms[0]: unknown algorithm \"nsga9\""), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(Path("out")));
  EXPECT_EQ(RunTool("experiment --out " + Path("out")).exit_code, 2);
  const CommandResult help = RunTool("--help");
  EXPECT_NE(help.out.find("--suite"), std::string::npos);
  EXPECT_NE(help.out.find("--local-workers=0"), std::string::npos) << help.out;
}

}  // namespace
