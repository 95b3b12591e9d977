// A full disk through the real binaries: `neuroaction moea solve --out` (and
// its standard output), `neuroaction highway render`,
// `neuroaction-coordinator` and `neuroaction experiment --suite` on a
// tmpfs of a few kilobytes mounted by the test (tests/support/tiny_tmpfs.h)
// exit 1 with stderr naming the file and "No space left on device", and
// leave no file, empty or partial, at a final name (a file already there
// keeps its old contents) and no summary.json.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/binary_test.h"
#include "tests/support/tiny_tmpfs.h"

namespace neuroaction {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::CommandResult;

class FullDisk : public testing::BinaryTest {
 protected:
  // A tmpfs of `size` bytes at Path("disk"); false (the test skips) where
  // mounting is not permitted.
  bool Mount(size_t size) {
    tmpfs_.emplace(disk(), size);
    return tmpfs_->mounted();
  }
  void TearDown() override {
    tmpfs_.reset();  // unmounted before the scratch directory goes
    BinaryTest::TearDown();
  }
  fs::path disk() const { return dir_ / "disk"; }

  // Every regular file under the disk (symbolic links aside), relative to
  // it, with its contents.
  std::map<std::string, std::string> Files() const {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(disk())) {
      if (!entry.is_symlink() && entry.is_regular_file()) files[fs::relative(entry.path(), disk()).string()] = testing::ReadText(entry.path());
    }
    return files;
  }

  std::optional<testing::TinyTmpfs> tmpfs_;
};

#define SKIP_UNLESS_MOUNTED(size) \
  if (!Mount(size)) GTEST_SKIP() << "no full-disk test: cannot mount a tmpfs here (" << tmpfs_->reason() << ")"

TEST_F(FullDisk, MoeaSolveExitsOneNamingTheCsvAndKeepsTheOldOne) {
  SKIP_UNLESS_MOUNTED(64 * 1024);
  const std::string out = (disk() / "front.csv").string();
  Write("disk/front.csv", "f1,f2\nold\n");
  ASSERT_TRUE(tmpfs_->Fill());
  const CommandResult run =
      RunTool("moea solve --problem zdt1 --algorithm nsga2 --population 20 --generations 2 --out " + out);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("neuroaction moea solve: cannot write '" + out + "': No space left on device\n"));
  EXPECT_EQ(run.out, "");  // no quality line for a run whose front was lost
  const std::map<std::string, std::string> files = Files();
  EXPECT_EQ(files.size(), 2u);
  EXPECT_EQ(files.at("front.csv"), "f1,f2\nold\n");
}

TEST_F(FullDisk, HighwayRenderExitsOneNamingThePngAndLeavesNone) {
  SKIP_UNLESS_MOUNTED(64 * 1024);
  ASSERT_TRUE(tmpfs_->Fill());
  const std::string frames = (disk() / "frames").string();
  const CommandResult run = RunTool("highway render --seed 0 --actions 1,3 --out " + frames);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "neuroaction highway: cannot write '" + frames + "/frame_000.png': No space left on device\n");
  EXPECT_EQ(Files().size(), 1u);  // the filler alone
}

TEST_F(FullDisk, StandardOutputThatCannotBeWrittenIsAFailure) {
  SKIP_UNLESS_MOUNTED(64 * 1024);
  ASSERT_TRUE(tmpfs_->Fill());
  const std::string quality = (disk() / "quality.json").string();
  const CommandResult run =
      RunTool("moea solve --problem zdt1 --algorithm nsga2 --population 20 --generations 2 > " + quality);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("neuroaction: cannot write standard output: No space left on device\n"));
}

// A full disk before the run: refused before anything is evaluated, with
// the file it could not write, and nothing left behind.
TEST_F(FullDisk, CoordinatorStopsAtTheLockFileBeforeEvaluating) {
  const std::string config = Write("small.json", R"({"population": 4, "evaluations": 8, "test_seeds": 2})");
  SKIP_UNLESS_MOUNTED(64 * 1024);
  ASSERT_TRUE(tmpfs_->Fill());
  const fs::path run = disk() / "run";
  const CommandResult refused =
      RunBinary("neuroaction-coordinator", "--config " + config + " --out " + run.string() + " --local-workers 1");
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("neuroaction-coordinator: cannot write the lock file " +
                                     (run / "run.lock").string() + ": No space left on device\n"));
  EXPECT_THAT(refused.err, ::testing::Not(HasSubstr("generation")));
  EXPECT_EQ(fs::directory_iterator(run), fs::directory_iterator());
}

// A run's disk full when its output is written: the run store lives on a
// roomy disk (DIR/run.sqlite is a symbolic link to a complete run's store,
// SQLite keeps its journal beside the real file), DIR on the full tmpfs
// with a summary.json of an earlier run, and the run resumed there: the
// coordinator exits 1 naming the first policy file, the old summary.json is
// gone and no output file is left.
TEST_F(FullDisk, CoordinatorExitsOneNamingTheFileAndLeavesNoSummary) {
  const std::string config = Write("small.json", R"({"population": 4, "evaluations": 8, "test_seeds": 2})");
  const fs::path stored = dir_ / "stored";
  const CommandResult whole =
      RunBinary("neuroaction-coordinator", "--config " + config + " --out " + stored.string() + " --local-workers 1");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  SKIP_UNLESS_MOUNTED(64 * 1024);
  const fs::path run = disk() / "run";
  fs::create_directories(run);
  fs::create_symlink(stored / "run.sqlite", run / "run.sqlite");
  Write("disk/run/summary.json", testing::ReadText(stored / "summary.json"));
  // The lock file keeps the page its holder note needs (it is rewritten in place).
  Write("disk/run/run.lock", std::string(4096, ' '));
  ASSERT_TRUE(tmpfs_->Fill());
  const CommandResult resumed =
      RunBinary("neuroaction-coordinator", "--resume " + run.string() + " --local-workers 1");
  EXPECT_EQ(resumed.exit_code, 1) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("neuroaction-coordinator: cannot write '" + (run / "policies/0.safetensors").string() +
                                     "': No space left on device\n"));
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  std::map<std::string, std::string> files = Files();
  EXPECT_EQ(files.size(), 1u) << files.begin()->first;  // the filler alone
  EXPECT_EQ(fs::directory_iterator(run / "policies"), fs::directory_iterator());
}

// A suite whose disk fills up part way: exit 1 naming the file, and every
// run directory either complete (summary.json beside all of its files,
// whole) or without summary.json; no empty file anywhere.
TEST_F(FullDisk, SuiteStopsNamingTheFileAndLeavesOnlyCompleteRunsWithSummaries) {
  // The smoke suite writes about 1.5 MB (each MOEA run's run.sqlite about
  // 300 KB, its write-ahead log more while it runs); 1 MiB holds its first
  // run only.
  SKIP_UNLESS_MOUNTED(1024 * 1024);
  const fs::path out = disk() / "smoke";
  const CommandResult run = RunTool("experiment --suite smoke --out " + out.string() + " --local-workers 1");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  // Whichever file meets the full disk is named: an output file, or the run
  // store in the middle of a generation's commit (SQLite's own words).
  EXPECT_THAT(run.err, ::testing::AnyOf(HasSubstr("cannot write '" + out.string() + "/"),
                                        HasSubstr("/run.sqlite: ")))
      << run.err;
  EXPECT_THAT(run.err, ::testing::AnyOf(HasSubstr(": No space left on device\n"), HasSubstr(": database or disk is full")))
      << run.err;
  int complete = 0;
  int incomplete = 0;
  for (const std::string group : {"runs/nsga2", "runs/moead", "baseline/morl-pg"}) {
    for (int k = 0; k < 2; ++k) {
      const fs::path directory = out / group / ("seed-" + std::to_string(k));
      if (!fs::exists(directory)) continue;
      if (!fs::exists(directory / "summary.json")) {
        ++incomplete;
        continue;
      }
      ++complete;
      const std::string summary = testing::ReadText(directory / "summary.json");
      EXPECT_THAT(summary, HasSubstr("\"front_test\"")) << directory;
      EXPECT_EQ(summary.substr(summary.size() - 2), "}\n") << directory;
      for (const char* file : {"generations.csv", "front.csv", "layout.json", "policies/0.safetensors"}) {
        EXPECT_TRUE(fs::exists(directory / file)) << directory / file;
      }
    }
  }
  EXPECT_GE(complete, 1) << run.err;
  EXPECT_EQ(incomplete, 1) << run.err;  // the run being written when the disk filled up
  for (const auto& [name, contents] : Files()) {
    EXPECT_FALSE(contents.empty()) << name;
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace neuroaction
