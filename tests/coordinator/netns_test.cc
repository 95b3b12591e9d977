// Workers on other "hosts": each in its own network namespace, joined to the
// coordinator's by a veth link. Cutting a link mid-run (ip link set down)
// keeps the TCP connection open with its data queued, so nothing but the
// call deadline notices; the batch must go to the other worker and the run
// end with the embedded run's directory. Needs root and `ip netns`; skipped,
// saying why, where namespaces cannot be made. Namespaces (and with them the
// veth links) are deleted in teardown.
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"
#include "tests/support/ports.h"
#include "tests/support/run_directory.h"

namespace {

using neuroaction::testing::ChildProcess;
using neuroaction::testing::CommandResult;
using neuroaction::testing::WaitUntil;
using std::chrono::seconds;

// 30 generations: seconds of work after the cut, longer than the deadline.
constexpr char kRun[] = R"({"population": 20, "evaluations": 600, "seed": 5, "test_seeds": 3})";
const std::string kBin = NEUROACTION_BIN_DIR;

class NetnsTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    if (::geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
    if (RunShell("command -v ip").exit_code != 0) GTEST_SKIP() << "the ip tool (iproute2) is not installed";
    const int id = static_cast<int>(::getpid() % 40000);
    subnet_ = 200 + static_cast<int>(::getpid() % 50);
    for (int w = 1; w <= 2; ++w) {
      const std::string ns = "na" + std::to_string(id) + "w" + std::to_string(w);
      const std::string veth = "na" + std::to_string(id) + "v" + std::to_string(w);
      const CommandResult made = RunShell("ip netns add " + ns);
      if (made.exit_code != 0) GTEST_SKIP() << "cannot create a network namespace here: " << made.err;
      namespaces_.push_back(ns);
      veths_.push_back(veth);
      const std::string host = Ip(w, 1);
      const std::string peer = Ip(w, 2);
      const CommandResult link = RunShell(
          "ip link add " + veth + " type veth peer name eth0 netns " + ns + " && ip addr add " + host + "/24 dev " +
          veth + " && ip link set " + veth + " up && ip netns exec " + ns + " ip addr add " + peer +
          "/24 dev eth0 && ip netns exec " + ns + " ip link set eth0 up && ip netns exec " + ns + " ip link set lo up");
      if (link.exit_code != 0) GTEST_SKIP() << "cannot link a network namespace with veth: " << link.err;
    }
  }

  void TearDown() override {
    processes_.clear();  // kills them
    for (const std::string& ns : namespaces_) {
      const CommandResult gone = RunShell("ip netns del " + ns);
      EXPECT_EQ(gone.exit_code, 0) << gone.err;
    }
    BinaryTest::TearDown();
  }

  // Worker w's link: host side .1, namespace side .2.
  std::string Ip(int w, int host) const {
    return "10." + std::to_string(subnet_) + "." + std::to_string(w) + "." + std::to_string(host);
  }
  std::string WorkerAddress(int w) const { return Ip(w, 2) + ":50051"; }

  int subnet_ = 0;
  std::vector<std::string> namespaces_;
  std::vector<std::string> veths_;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(NetnsTest, ALinkCutMidRunIsNoticedByTheDeadlineAndChangesNothing) {
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + Write("run.json", kRun) +
                                                                          " --out " + Path("embedded") +
                                                                          " --local-workers 2");
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  for (int w = 1; w <= 2; ++w) {
    processes_.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/sbin/ip", "netns", "exec", namespaces_[static_cast<size_t>(w - 1)],
                                 kBin + "/neuroaction-worker", "--listen", WorkerAddress(w), "--threads", "1",
                                 "--insecure"},  // a veth address: plaintext off loopback
        Path("worker" + std::to_string(w) + ".out"), Path("worker" + std::to_string(w) + ".err")));
  }
  const int status_port = neuroaction::testing::FreePortRange(1);
  ASSERT_NE(status_port, 0);
  const std::string listen = "127.0.0.1:" + std::to_string(status_port);
  processes_.push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{kBin + "/neuroaction-coordinator", "--config", Path("run.json"), "--out", Path("run"),
                               "--workers", WorkerAddress(1) + "," + WorkerAddress(2), "--listen", listen,
                               "--batch-timeout", "1"},
      Path("coordinator.out"), Path("coordinator.err")));
  ChildProcess& coordinator = *processes_.back();

  // Cut worker 1's link while it holds a batch of a later generation.
  const bool busy = WaitUntil(
      [&] {
        const CommandResult status = RunBinary("neuroaction-status", "--coordinator " + listen + " --json");
        if (status.exit_code != 0) return false;
        const nlohmann::json json = nlohmann::json::parse(status.out, nullptr, false);
        if (!json.is_object() || json["generation"].get<int>() < 2) return false;
        for (const nlohmann::json& worker : json["workers"]) {
          if (worker["address"] == WorkerAddress(1) && worker["in_flight"].get<int>() > 0) return true;
        }
        return false;
      },
      seconds(60));
  ASSERT_TRUE(busy) << coordinator.err();
  const CommandResult cut = RunShell("ip link set " + veths_[0] + " down");
  ASSERT_EQ(cut.exit_code, 0) << cut.err;

  const std::optional<int> code = coordinator.Wait(std::chrono::milliseconds(120000));
  ASSERT_TRUE(code.has_value()) << coordinator.err();
  ASSERT_EQ(*code, 0) << coordinator.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("run"), Path("embedded"));
  const std::string log = coordinator.err();
  // The cut batch is copied to the other worker once late, and the call
  // itself ends at its deadline: nothing else could notice.
  EXPECT_NE(log.find("worker " + WorkerAddress(1) + " failed: DEADLINE_EXCEEDED"), std::string::npos) << log;
}

}  // namespace
