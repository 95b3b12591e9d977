// The coordinator killed with SIGKILL in the middle of a run and resumed with
// --resume ends with exactly the run directory of an uninterrupted run of the
// same experiment (timing fields aside): the real binary, as a crash would
// leave it.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/sqlite_rows.h"

namespace {

namespace fs = std::filesystem;

using neuroaction::testing::ReadText;
using neuroaction::testing::Rows;

// 30 generations of 20 candidates: a few seconds on one thread, long enough
// to be killed in the middle. With noise handling the same 30 generations
// re-evaluate the population too (20 + 29 x 40 = 1180 evaluations), and the
// checkpoint carries each survivor's evaluation count and sums.
struct ResumeCase {
  const char* name;
  const char* config;
  const char* evaluations;  // rows of the evaluations table
};
constexpr ResumeCase kRuns[] = {
    {"paper", R"({"population": 20, "evaluations": 600, "seed": 11, "test_seeds": 5})", "i600|"},
    {"average",
     R"({"population": 20, "evaluations": 1180, "seed": 11, "test_seeds": 5, "noise_handling": "average"})",
     "i1180|"},
};
constexpr int64_t kGenerations = 30;

// Every file under `root`, relative to it.
std::set<std::string> Files(const fs::path& root) {
  std::set<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), root).string());
  }
  return files;
}

// The last committed generation, or -1 while the store cannot be read yet.
int64_t CommittedGeneration(const fs::path& database) {
  if (!fs::exists(database)) return -1;
  sqlite3* db = nullptr;
  int64_t generation = -1;
  if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT COALESCE(MAX(generation), 0) FROM checkpoint", -1, &statement, nullptr) ==
            SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      generation = sqlite3_column_int64(statement, 0);
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return generation;
}

// generations.csv without its seconds column.
std::string UntimedGenerations(const fs::path& csv) {
  std::istringstream in(ReadText(csv));
  std::string line;
  std::string kept;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    if (fields.size() != 6) ADD_FAILURE() << "generations.csv line '" << line << "'";
    if (fields.size() > 4) fields.erase(fields.begin() + 4);  // seconds
    for (const std::string& field : fields) kept += field + ",";
    kept += "\n";
  }
  return kept;
}

class CoordinatorResumeTest : public neuroaction::testing::BinaryTest {};
class KilledRunTest : public CoordinatorResumeTest, public ::testing::WithParamInterface<ResumeCase> {};

TEST_P(KilledRunTest, KilledMidRunAndResumedEndsWithTheFilesOfAnUninterruptedRun) {
  const std::string config = Write("run.json", GetParam().config);
  const fs::path killed = dir_ / "killed";
  const fs::path whole = dir_ / "whole";
  const std::string binary = std::string(NEUROACTION_BIN_DIR) + "/neuroaction-coordinator";

  const pid_t child = fork();
  ASSERT_GE(child, 0) << std::strerror(errno);
  if (child == 0) {
    const std::string log = (dir_ / "killed.log").string();
    if (freopen(log.c_str(), "w", stderr) == nullptr) _exit(127);
    execl(binary.c_str(), binary.c_str(), "--config", config.c_str(), "--out", killed.c_str(), "--local-workers", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few generations are committed.
  const fs::path store = killed / "run.sqlite";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int64_t committed = -1;
  int status = 0;
  bool exited = false;
  while (std::chrono::steady_clock::now() < deadline) {
    committed = CommittedGeneration(store);
    if (committed >= 3) break;
    if (waitpid(child, &status, WNOHANG) == child) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!exited) {
    ASSERT_EQ(kill(child, SIGKILL), 0) << std::strerror(errno);
    ASSERT_EQ(waitpid(child, &status, 0), child);
  }
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run ended before it could be killed; log:\n"
                                                                  << ReadText(dir_ / "killed.log");
  ASSERT_GE(committed, 3);
  ASSERT_FALSE(fs::exists(killed / "summary.json"));

  const neuroaction::testing::CommandResult resumed =
      RunBinary("neuroaction-coordinator", "--resume " + killed.string() + " --local-workers 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  // Where it continued, as the resumed coordinator read the store (no
  // reader here: a read-only connection may not recover a killed writer's
  // write-ahead log): at least where the kill was seen, before the end.
  std::smatch resumed_at;
  ASSERT_TRUE(std::regex_search(resumed.err, resumed_at, std::regex("resuming after generation ([0-9]+) of 30")))
      << resumed.err;
  const int64_t continued_after = std::stoll(resumed_at[1].str());
  EXPECT_GE(continued_after, committed);
  EXPECT_LT(continued_after, kGenerations) << "killed after the last generation: nothing was resumed";

  const neuroaction::testing::CommandResult uninterrupted =
      RunBinary("neuroaction-coordinator", "--config " + config + " --out " + whole.string() + " --local-workers 1");
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.err;

  // The same files (the write-ahead log is gone from both) ...
  ASSERT_EQ(Files(killed), Files(whole));
  ASSERT_TRUE(Files(whole).count("run.sqlite"));
  for (const std::string& file : Files(whole)) {
    SCOPED_TRACE(file);
    if (file == "summary.json") {
      nlohmann::json a = nlohmann::json::parse(ReadText(killed / file));
      nlohmann::json b = nlohmann::json::parse(ReadText(whole / file));
      a.erase("wall_seconds");
      b.erase("wall_seconds");
      EXPECT_EQ(a, b);
    } else if (file == "generations.csv") {
      EXPECT_EQ(UntimedGenerations(killed / file), UntimedGenerations(whole / file));
    } else if (file != "run.sqlite") {
      EXPECT_EQ(ReadText(killed / file), ReadText(whole / file));
    }
  }
  // ... and the same rows in the run store, timing columns aside.
  for (const char* sql : {
           "SELECT config, algorithm, seed, episodes_per_evaluation, records_episodes, population, "
           "planned_generations, state, message, front_size, hv_train, hv_test FROM run",
           "SELECT * FROM checkpoint",
           "SELECT generation, evaluations, hypervolume, front_size, episode_seeds FROM generations ORDER BY 1",
           "SELECT * FROM workers ORDER BY 1",
           "SELECT * FROM evaluations ORDER BY 1",
           "SELECT * FROM episodes ORDER BY 1, 2",
       }) {
    SCOPED_TRACE(sql);
    const std::vector<std::string> expected = Rows(whole / "run.sqlite", sql);
    EXPECT_EQ(Rows(killed / "run.sqlite", sql), expected);
  }
  EXPECT_EQ(Rows(whole / "run.sqlite", "SELECT COUNT(*) FROM evaluations"),
            std::vector<std::string>{GetParam().evaluations});
  EXPECT_EQ(Rows(whole / "run.sqlite", "SELECT state FROM run"), std::vector<std::string>{"bfinished|"});
}

INSTANTIATE_TEST_SUITE_P(NoiseHandling, KilledRunTest, ::testing::ValuesIn(kRuns),
                         [](const ::testing::TestParamInfo<ResumeCase>& info) { return std::string(info.param.name); });

TEST_F(CoordinatorResumeTest, ResumeNeedsARunAndTakesNoExperimentFlags) {
  const neuroaction::testing::CommandResult nothing =
      RunBinary("neuroaction-coordinator", "--resume " + (dir_ / "none").string());
  EXPECT_NE(nothing.exit_code, 0);
  EXPECT_NE(nothing.err.find((dir_ / "none").string() + " holds no run to resume (no run.sqlite)"), std::string::npos)
      << nothing.err;

  const neuroaction::testing::CommandResult mixed =
      RunBinary("neuroaction-coordinator", "--resume " + dir_.string() + " --seed 4");
  EXPECT_NE(mixed.exit_code, 0);
  EXPECT_NE(mixed.err.find("--resume DIR continues the experiment recorded in DIR/run.sqlite"), std::string::npos)
      << mixed.err;

  // A finished run's directory is not overwritten by a new run.
  const std::string config = Write("small.json", R"({"population": 4, "evaluations": 8, "test_seeds": 2})");
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(RunBinary("neuroaction-coordinator", "--config " + config + " --out " + out).exit_code, 0);
  const neuroaction::testing::CommandResult again =
      RunBinary("neuroaction-coordinator", "--config " + config + " --out " + out);
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.err.find(out + " holds a run already (summary.json, run.sqlite, generations.csv, front.csv, "
                                 "layout.json, policies): continue it with --resume " + out),
            std::string::npos)
      << again.err;
}

}  // namespace
