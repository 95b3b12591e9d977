// deploy/local-cluster.sh: a coordinator and N worker processes on loopback
// give the embedded run's result, and nothing of theirs is left running.
#include <signal.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/deploy/deploy_support.h"
#include "tests/support/binary_test.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::CommandResult;

class LocalClusterTest : public neuroaction::testing::BinaryTest {
 protected:

  // Runs the script with `workers` workers on free ports.
  CommandResult Cluster(int workers, const std::string& flags) const {
    const int ports = neuroaction::testing::FreePortRange(workers + 1);
    return RunShell("NEUROACTION_BIN=" + std::string(NEUROACTION_BIN_DIR) + " NEUROACTION_STATUS_PORT=" +
                    std::to_string(ports) + " NEUROACTION_PORT=" + std::to_string(ports + 1) + " " +
                    neuroaction::testing::kSourceDir + "/deploy/local-cluster.sh " + std::to_string(workers) + " " +
                    flags);
  }

  // The PIDs the script reported for its processes ("... (pid N) ...").
  static std::vector<pid_t> ReportedPids(const std::string& log) {
    std::vector<pid_t> pids;
    static const std::regex pid(R"(local-cluster: \w+[^(]*\(pid (\d+)\))");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), pid); it != std::sregex_iterator(); ++it) {
      pids.push_back(std::stoi((*it)[1]));
    }
    return pids;
  }
};

TEST_F(LocalClusterTest, TwoWorkersGiveTheEmbeddedFrontAndAreGoneAfterwards) {
  if (const std::string missing = neuroaction::testing::DistributedModeMissing(); !missing.empty()) {
    GTEST_SKIP() << missing;
  }
  const std::string config = Write("small.json", neuroaction::testing::kDeploySmallRun);
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + config + " --out " + Path("embedded"));
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;
  const CommandResult cluster = Cluster(2, "--config " + config + " --out " + Path("cluster"));
  ASSERT_EQ(cluster.exit_code, 0) << cluster.err;
  const std::vector<pid_t> pids = ReportedPids(cluster.err);
  EXPECT_EQ(pids.size(), 3u) << cluster.err;  // two workers and the coordinator
  for (pid_t pid : pids) EXPECT_NE(::kill(pid, 0), 0) << "pid " << pid << " is still running";
  neuroaction::testing::ExpectSameResult(Path("cluster"), Path("embedded"));
}

TEST_F(LocalClusterTest, AFailingCoordinatorStillStopsTheWorkers) {
  if (const std::string missing = neuroaction::testing::DistributedModeMissing(); !missing.empty()) {
    GTEST_SKIP() << missing;
  }
  const CommandResult cluster = Cluster(2, "--config " + Path("missing.json") + " --out " + Path("never"));
  EXPECT_NE(cluster.exit_code, 0);
  EXPECT_NE(cluster.err.find("missing.json"), std::string::npos) << cluster.err;
  const std::vector<pid_t> pids = ReportedPids(cluster.err);
  EXPECT_EQ(pids.size(), 3u) << cluster.err;
  for (pid_t pid : pids) EXPECT_NE(::kill(pid, 0), 0) << "pid " << pid << " is still running";
  EXPECT_FALSE(fs::exists(Path("never") + "/summary.json"));
}

TEST_F(LocalClusterTest, ABadWorkerCountIsAUsageError) {
  const CommandResult cluster = Cluster(0, "--out " + Path("never"));
  EXPECT_EQ(cluster.exit_code, 2);
  EXPECT_EQ(cluster.err, "usage: " + neuroaction::testing::kSourceDir +
                             "/deploy/local-cluster.sh N [coordinator flags]   (N = number of workers, 1..256)\n");
}

}  // namespace
