// deploy/slurm/neuroaction.sbatch on a real (one-node, private) Slurm cluster:
// the coordinator and three workers as job steps of one job give the embedded
// run's result bit for bit. tests/deploy/slurm-one-node.sh starts the cluster
// (munged, slurmctld, slurmd in a scratch folder) and stops each daemon by PID.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "gtest/gtest.h"
#include "tests/deploy/deploy_support.h"
#include "tests/support/binary_test.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::CommandResult;
using neuroaction::testing::kSourceDir;

const std::string kHarness = kSourceDir + "/tests/deploy/slurm-one-node.sh";

class SlurmTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    if (::geteuid() != 0) GTEST_SKIP() << "starting slurmd and a private munged needs root";
    for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "scontrol", "setpriv"}) {
      if (RunShell(std::string("command -v ") + tool).exit_code != 0) {
        GTEST_SKIP() << tool << " is not installed (deploy/install-deps.sh installs Slurm and munge)";
      }
    }
    if (const std::string missing = neuroaction::testing::DistributedModeMissing(); !missing.empty()) {
      GTEST_SKIP() << missing;
    }
    const int daemon_ports = neuroaction::testing::FreePortRange(2);
    ASSERT_NE(daemon_ports, 0) << "no two free ports for slurmctld and slurmd";
    // Short, for munged's socket path (at most 107 bytes).
    char cluster[] = "/tmp/neuroaction-slurm-XXXXXX";
    ASSERT_NE(::mkdtemp(cluster), nullptr);
    cluster_ = cluster;
    started_ = true;
    const CommandResult up = RunShell(kHarness + " start " + cluster_ + " " + std::to_string(daemon_ports) + " " +
                                      std::to_string(daemon_ports + 1));
    ASSERT_EQ(up.exit_code, 0) << up.err;
  }

  void TearDown() override {
    if (started_) {
      const CommandResult down = RunShell(kHarness + " stop " + cluster_);
      EXPECT_EQ(down.exit_code, 0) << down.err;
      EXPECT_FALSE(fs::exists(cluster_ + "/pids")) << "a daemon was not stopped";
      if (HasFailure()) std::fprintf(stderr, "%s", neuroaction::testing::ReadText(cluster_ + "/log/slurmctld.log").c_str());
      fs::remove_all(cluster_);
    }
    BinaryTest::TearDown();
  }

  // Slurm's clients for this cluster.
  CommandResult Slurm(const std::string& command) const {
    return RunShell("SLURM_CONF=" + cluster_ + "/slurm.conf " + command);
  }

  // Polls the job until it leaves the queue's live states; its final `scontrol show job -o` line.
  std::string WaitForJob(const std::string& job, std::chrono::seconds limit) const {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    std::string line;
    while (std::chrono::steady_clock::now() < deadline) {
      line = Slurm("scontrol show job -o " + job).out;
      if (line.find("JobState=PENDING") == std::string::npos && line.find("JobState=RUNNING") == std::string::npos &&
          line.find("JobState=COMPLETING") == std::string::npos && line.find("JobState=CONFIGURING") == std::string::npos) {
        return line;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return "still running after " + std::to_string(limit.count()) + " s: " + line;
  }

  std::string cluster_;
  bool started_ = false;
};

TEST_F(SlurmTest, SbatchScriptWithThreeWorkerTasksGivesTheEmbeddedFront) {
  const std::string config = Write("small.json", neuroaction::testing::kDeploySmallRun);
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + config + " --out " + Path("embedded"));
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  // Three worker tasks on the node's two CPUs: the job and its steps overcommit.
  const int ports = neuroaction::testing::FreePortRange(4);
  ASSERT_NE(ports, 0);
  const std::string environment = "NEUROACTION_BIN=" + std::string(NEUROACTION_BIN_DIR) + " NEUROACTION_OUT=" +
                                  Path("slurm-run") + " NEUROACTION_PORT=" + std::to_string(ports + 1) +
                                  " NEUROACTION_STATUS_PORT=" + std::to_string(ports) +
                                  " NEUROACTION_LISTEN_HOST=127.0.0.1 ";
  const CommandResult submitted =
      Slurm(environment + "sbatch --parsable --ntasks=3 --cpus-per-task=1 --overcommit --chdir=" + dir_.string() +
            " --output=" + Path("job.out") + " " + kSourceDir + "/deploy/slurm/neuroaction.sbatch --config " + config);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = submitted.out.substr(0, submitted.out.find_first_of(";\n"));

  const std::string state = WaitForJob(job, std::chrono::seconds(120));
  const std::string log = neuroaction::testing::ReadText(Path("job.out"));
  ASSERT_NE(state.find("JobState=COMPLETED"), std::string::npos) << state << "\n" << log;
  EXPECT_NE(state.find("ExitCode=0:0"), std::string::npos) << state;
  const std::string p = std::to_string(ports + 1);
  const std::string workers = "127.0.0.1:" + p + ",127.0.0.1:" + std::to_string(ports + 2) + ",127.0.0.1:" +
                              std::to_string(ports + 3);
  EXPECT_NE(log.find("neuroaction: 3 workers (" + workers + "), 1 threads each"), std::string::npos) << log;
  EXPECT_NE(log.find("neuroaction: coordinator exited with 0"), std::string::npos) << log;
  neuroaction::testing::ExpectSameResult(Path("slurm-run"), Path("embedded"));
}

}  // namespace
