// The run directory's guards, through the real binary: --out is created and
// checked before anything is evaluated, a directory holding a run is refused
// unless --overwrite or --resume, and a second coordinator is kept out by the
// lock file with a message naming the holder's PID and host.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"

namespace {

namespace fs = std::filesystem;

using neuroaction::testing::ChildProcess;
using neuroaction::testing::CommandResult;
using neuroaction::testing::ReadText;
using neuroaction::testing::WaitUntil;

constexpr char kSmall[] = R"({"population": 4, "evaluations": 8, "test_seeds": 2})";

// summary.json without its timing.
nlohmann::json UntimedSummary(const fs::path& directory) {
  nlohmann::json summary = nlohmann::json::parse(ReadText(directory / "summary.json"));
  summary.erase("wall_seconds");
  return summary;
}

class RunDirectoryTest : public neuroaction::testing::BinaryTest {
 protected:
  CommandResult Coordinator(const std::string& arguments) const {
    return RunBinary("neuroaction-coordinator", arguments);
  }
};

TEST_F(RunDirectoryTest, ADirectoryHoldingARunIsRefusedUnlessOverwriteStartsAfresh) {
  const std::string config = Write("small.json", kSmall);
  const std::string out = Path("out");
  ASSERT_EQ(Coordinator("--config " + config + " --seed 1 --out " + out).exit_code, 0);
  Write("out/notes.txt", "the user's own file");

  const CommandResult again = Coordinator("--config " + config + " --seed 2 --out " + out);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find(out + " holds a run already (summary.json, run.sqlite, generations.csv, front.csv, "
                                 "layout.json, policies): continue it with --resume " +
                           out + ", start it afresh with --overwrite, or choose another --out"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(again.err.find("generation 1/"), std::string::npos) << "refused only after evaluating:\n" << again.err;
  EXPECT_EQ(UntimedSummary(out)["config"]["seed"], 1) << "the refused run changed the directory";

  // Temporaries of a writer killed mid-write (io::WriteFile's names) go when
  // the run starts over.
  Write("out/front.csv.tmp-4242-4243", "half a fr");
  Write("out/policies/0.safetensors.tmp-4242-4243", "half a pol");
  // --overwrite: the seed-2 run, exactly as in a fresh directory; the
  // user's file stays.
  const CommandResult overwritten = Coordinator("--config " + config + " --seed 2 --out " + out + " --overwrite");
  ASSERT_EQ(overwritten.exit_code, 0) << overwritten.err;
  const std::string fresh = Path("fresh");
  ASSERT_EQ(Coordinator("--config " + config + " --seed 2 --out " + fresh).exit_code, 0);
  EXPECT_EQ(UntimedSummary(out), UntimedSummary(fresh));
  for (const char* file : {"front.csv", "layout.json"}) {
    EXPECT_EQ(ReadText(fs::path(out) / file), ReadText(fs::path(fresh) / file)) << file;
  }
  EXPECT_EQ(ReadText(fs::path(out) / "notes.txt"), "the user's own file");
  EXPECT_FALSE(fs::exists(fs::path(out) / "run.lock")) << "the lock file outlived the run";
  EXPECT_FALSE(fs::exists(fs::path(out) / "front.csv.tmp-4242-4243"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "policies" / "0.safetensors.tmp-4242-4243"));

  const CommandResult both = Coordinator("--resume " + out + " --overwrite");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("it takes no --out, --config, --algorithm, --seed, --evaluations, --population, "
                          "--record-episodes or --overwrite"),
            std::string::npos)
      << both.err;
}

TEST_F(RunDirectoryTest, OutIsCreatedAndCheckedBeforeAnyEvaluation) {
  const std::string config = Write("small.json", kSmall);
  const std::string nested = Path("a/b/c");
  ASSERT_EQ(Coordinator("--config " + config + " --out " + nested).exit_code, 0);
  EXPECT_TRUE(fs::exists(fs::path(nested) / "summary.json"));

  const std::string file = Write("file", "not a directory");
  const CommandResult not_directory = Coordinator("--config " + config + " --out " + file);
  EXPECT_EQ(not_directory.exit_code, 2);
  EXPECT_NE(not_directory.err.find("the run directory " + file + " is not a directory"), std::string::npos)
      << not_directory.err;

  const CommandResult under_file = Coordinator("--config " + config + " --out " + file + "/run");
  EXPECT_EQ(under_file.exit_code, 2);
  EXPECT_NE(under_file.err.find("cannot create the run directory " + file + "/run: "), std::string::npos)
      << under_file.err;

  // /proc takes no new files, whoever asks (root included).
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc here: the unwritable-directory case is not checked";
  const CommandResult unwritable = Coordinator("--config " + config + " --out /proc");
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.err.find("cannot create the lock file /proc/run.lock: "), std::string::npos) << unwritable.err;
  EXPECT_NE(unwritable.err.find("(is /proc writable?)"), std::string::npos) << unwritable.err;
  for (const CommandResult* refused : {&not_directory, &under_file, &unwritable}) {
    EXPECT_EQ(refused->err.find("generation 1/"), std::string::npos) << refused->err;
  }
}

TEST_F(RunDirectoryTest, ASecondCoordinatorIsKeptOutByTheLockNamingItsHolder) {
  // 30 generations on one thread: seconds, long enough to be caught running.
  const std::string config = Write("run.json", R"({"population": 20, "evaluations": 600, "seed": 3, "test_seeds": 2})");
  const std::string out = Path("out");
  const fs::path lock = fs::path(out) / "run.lock";
  ChildProcess first({std::string(NEUROACTION_BIN_DIR) + "/neuroaction-coordinator", "--config", config, "--out", out,
                      "--local-workers", "1"},
                     Path("first.out"), Path("first.err"));
  char host[256] = {};
  ASSERT_EQ(gethostname(host, sizeof host - 1), 0);
  const std::string holder = "PID " + std::to_string(first.pid()) + " on host " + host;
  ASSERT_TRUE(WaitUntil([&] { return ReadText(lock) == holder + "\n" && fs::exists(fs::path(out) / "run.sqlite"); },
                        std::chrono::seconds(60)))
      << "lock file: '" << ReadText(lock) << "'; log:\n"
      << first.err();
  ASSERT_TRUE(first.running()) << first.err();

  for (const std::string& arguments : {"--config " + config + " --out " + out + " --overwrite", "--resume " + out}) {
    SCOPED_TRACE(arguments);
    const CommandResult second = Coordinator(arguments);
    EXPECT_EQ(second.exit_code, 1);
    EXPECT_NE(second.err.find(out + " is in use by another coordinator: " + holder + " holds " + lock.string() +
                              "; wait for it to end or stop it"),
              std::string::npos)
        << second.err;
  }
  ASSERT_TRUE(first.running()) << "the run ended before the second coordinator was refused:\n" << first.err();

  // Killed, it leaves the file behind but no lock: --resume takes it over.
  first.Kill();
  EXPECT_EQ(ReadText(lock), holder + "\n");
  const CommandResult resumed = Coordinator("--resume " + out + " --local-workers 2");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
  EXPECT_FALSE(fs::exists(lock));
}

}  // namespace
