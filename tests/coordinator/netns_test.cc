// Workers on other "hosts": each in its own network namespace, joined to the
// coordinator's by a veth link. Cutting a link mid-run (ip link set down)
// keeps the TCP connection open with its data queued, so nothing but the
// call deadline notices; the batch must go to the other worker and the run
// end with the embedded run's directory. Needs root and `ip netns`; skipped,
// saying why, where namespaces cannot be made (tests/support/network_namespaces.h).
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"
#include "tests/support/network_namespaces.h"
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
    std::string why;
    hosts_ = neuroaction::testing::NamespaceHosts::Make(2, dir_, why);
    if (hosts_ == nullptr) GTEST_SKIP() << why;
  }

  void TearDown() override {
    processes_.clear();  // kills them
    hosts_.reset();      // deletes the namespaces
    BinaryTest::TearDown();
  }

  std::string WorkerAddress(int w) const { return hosts_->Ip(w) + ":50051"; }

  std::unique_ptr<neuroaction::testing::NamespaceHosts> hosts_;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(NetnsTest, ALinkCutMidRunIsNoticedByTheDeadlineAndChangesNothing) {
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + Write("run.json", kRun) +
                                                                          " --out " + Path("embedded") +
                                                                          " --local-workers 2");
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  for (int w = 1; w <= 2; ++w) {
    std::vector<std::string> argv = hosts_->Exec(w);
    argv.insert(argv.end(), {kBin + "/neuroaction-worker", "--listen", WorkerAddress(w), "--threads", "1",
                             "--insecure"});  // a veth address: plaintext off loopback
    processes_.push_back(std::make_unique<ChildProcess>(argv, Path("worker" + std::to_string(w) + ".out"),
                                                        Path("worker" + std::to_string(w) + ".err")));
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
  const CommandResult cut = hosts_->SetLink(1, /*up=*/false);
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
