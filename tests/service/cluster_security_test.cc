// Cluster security with real processes on loopback (README.md, Securing a
// cluster): neuroaction-coordinator, neuroaction-worker, neuroaction-status
// and neuroaction-health with certificates made by openssl for the test.
// Workers do not push results: the coordinator pulls them from workers it
// chose (named with --workers, or registered). So "results from an
// unregistered peer are never accepted" means: a worker without the
// cluster's certificate or token can neither register nor be evaluated on,
// and never receives a batch. Every process is killed in teardown, every wait
// is bounded.
#include <signal.h>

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
#include "tests/support/test_certificates.h"

namespace {

using neuroaction::testing::ChildProcess;
using neuroaction::testing::CommandResult;
using neuroaction::testing::WaitUntil;
using std::chrono::seconds;

// 4 generations of 10: seconds of work.
constexpr char kSmallRun[] = R"({"population": 10, "evaluations": 40, "seed": 3, "test_seeds": 5})";

const std::string kBin = NEUROACTION_BIN_DIR;

class ClusterSecurityTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    certificates_ = std::make_unique<neuroaction::testing::TestCertificates>(dir_);
    if (!certificates_->ok()) GTEST_SKIP() << "no test certificates: " << certificates_->error();
    base_port_ = neuroaction::testing::FreePortRange(4);
    ASSERT_NE(base_port_, 0) << "no 4 free ports on 127.0.0.1";
  }

  std::string File(const std::string& name) const { return certificates_->File(name); }
  std::string Address(int index) const { return "127.0.0.1:" + std::to_string(base_port_ + index); }
  std::string CoordinatorAddress() const { return Address(0); }

  // A cluster member's flags: its certificate (`node` or `rogue`), the CA it
  // trusts, the token file.
  std::vector<std::string> Member(const std::string& certificate, const std::string& token = "token") const {
    return {"--tls-cert", File(certificate + ".pem"), "--tls-key", File(certificate + ".key"),
            "--tls-ca",   File("ca.pem"),             "--token-file", File(token)};
  }
  // The same as one shell word list, for neuroaction-status/-health.
  std::string Operator(const std::string& token = "token") const {
    std::string words = "--tls-ca " + File("ca.pem") + " --tls-cert " + File("operator.pem") + " --tls-key " +
                        File("operator.key");
    if (!token.empty()) words += " --token-file " + File(token);
    return words;
  }

  ChildProcess& Start(const std::string& name, std::vector<std::string> argv) {
    processes_.push_back(std::make_unique<ChildProcess>(argv, Path(name + ".out"), Path(name + ".err")));
    return *processes_.back();
  }

  // Worker `index` (1..3) on Address(index) with `flags`, once it listens.
  ChildProcess& StartWorker(int index, const std::vector<std::string>& flags) {
    std::vector<std::string> argv = {kBin + "/neuroaction-worker", "--listen", Address(index), "--threads", "2"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    ChildProcess& worker = Start("worker" + std::to_string(index), argv);
    EXPECT_TRUE(WaitUntil([&] { return !neuroaction::testing::PortIsFree(base_port_ + index) || !worker.running(); },
                          seconds(10)))
        << "worker " << index << " does not listen: " << worker.err();
    return worker;
  }

  // A coordinator on CoordinatorAddress() with `flags`, once it serves.
  ChildProcess& StartCoordinator(const std::string& out, const std::vector<std::string>& flags) {
    std::vector<std::string> argv = {kBin + "/neuroaction-coordinator", "--config", Write("run.json", kSmallRun),
                                     "--out", Path(out), "--listen", CoordinatorAddress()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    ChildProcess& coordinator = Start("coordinator", argv);
    EXPECT_TRUE(WaitUntil(
        [&] {
          return coordinator.err().find("serving registration, status and health") != std::string::npos ||
                 !coordinator.running();
        },
        seconds(20)))
        << coordinator.err();
    return coordinator;
  }

  CommandResult Status(const std::string& flags) const {
    return RunBinary("neuroaction-status", "--coordinator " + CoordinatorAddress() + " --json --timeout 5 " + flags);
  }

  std::unique_ptr<neuroaction::testing::TestCertificates> certificates_;
  int base_port_ = 0;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(ClusterSecurityTest, EveryBinaryListsTheSecurityFlagsWithTheirDefaults) {
  for (const char* binary : {"neuroaction-coordinator", "neuroaction-worker", "neuroaction-status", "neuroaction-health"}) {
    const CommandResult help = RunBinary(binary, "--help");
    EXPECT_EQ(help.exit_code, 0) << binary << ": " << help.err;
    for (const char* entry : {"--tls-cert=\"\"", "--tls-key=\"\"", "--tls-ca=\"\"", "--token-file=\"\"", "--insecure=false"}) {
      EXPECT_NE(help.out.find(entry), std::string::npos) << entry << " missing from " << binary << " --help:\n" << help.out;
    }
  }
}

TEST_F(ClusterSecurityTest, APlaintextClientToATlsServerIsRefused) {
  StartWorker(1, {"--tls-cert", File("node.pem"), "--tls-key", File("node.key")});
  const CommandResult plaintext = RunBinary("neuroaction-health", "--timeout 5s " + Address(1));
  EXPECT_EQ(plaintext.exit_code, 1) << plaintext.out;
  EXPECT_NE(plaintext.err.find("UNAVAILABLE"), std::string::npos) << plaintext.err;
  const CommandResult tls = RunBinary("neuroaction-health", "--timeout 5s --tls-ca " + File("ca.pem") + " " + Address(1));
  EXPECT_EQ(tls.exit_code, 0) << tls.err;
  EXPECT_EQ(tls.out, "SERVING\n");
  // A client that trusts another CA does not accept the server either.
  const CommandResult other =
      RunBinary("neuroaction-health", "--timeout 5s --tls-ca " + File("other-ca.pem") + " " + Address(1));
  EXPECT_EQ(other.exit_code, 1) << other.out;
}

TEST_F(ClusterSecurityTest, AMutualTlsRunWithATokenGivesTheEmbeddedRunDirectory) {
  const CommandResult embedded = RunBinary("neuroaction-coordinator", "--config " + Write("embedded.json", kSmallRun) +
                                                                          " --out " + Path("embedded") +
                                                                          " --local-workers 2");
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  // Both directions: the worker registers with the coordinator (its client
  // certificate and token checked there), the coordinator calls the
  // worker's Evaluate (the coordinator's certificate and token checked here).
  std::vector<std::string> coordinator_flags = Member("node");
  coordinator_flags.insert(coordinator_flags.end(), {"--workers", "registered", "--worker-timeout", "30"});
  ChildProcess& coordinator = StartCoordinator("run", coordinator_flags);
  std::vector<std::string> worker_flags = Member("node");
  worker_flags.insert(worker_flags.end(), {"--coordinator", CoordinatorAddress()});
  ChildProcess& worker = StartWorker(1, worker_flags);

  const std::optional<int> code = coordinator.Wait(std::chrono::milliseconds(60000));
  ASSERT_EQ(code, 0) << coordinator.err() << "\nworker:\n" << worker.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("run"), Path("embedded"));
  EXPECT_EQ(neuroaction::testing::WorkersInRunStore(Path("run")), 1);
  EXPECT_NE(coordinator.err().find("(mutual TLS, bearer token)"), std::string::npos) << coordinator.err();
  EXPECT_NE(worker.err().find("calls: mutual TLS, bearer token"), std::string::npos) << worker.err();
  EXPECT_NE(coordinator.err().find("worker " + Address(1) + " joined"), std::string::npos) << coordinator.err();
}

TEST_F(ClusterSecurityTest, AWorkerWithACertificateFromAnotherCaIsRefusedBothWays) {
  // The rogue trusts the cluster's CA (it is public) and has the token, but
  // its own certificate is from another CA: it cannot register, and the
  // coordinator, told its address, does not accept it as a server.
  std::vector<std::string> rogue_flags = Member("rogue");
  rogue_flags.insert(rogue_flags.end(), {"--coordinator", CoordinatorAddress()});
  ChildProcess& rogue = StartWorker(1, rogue_flags);
  std::vector<std::string> coordinator_flags = Member("node");
  coordinator_flags.insert(coordinator_flags.end(), {"--workers", Address(1), "--worker-timeout", "3"});
  ChildProcess& coordinator = StartCoordinator("run", coordinator_flags);

  const std::optional<int> code = coordinator.Wait(std::chrono::milliseconds(30000));
  EXPECT_EQ(code, 1) << coordinator.err();
  const std::string log = coordinator.err();
  EXPECT_NE(log.find("no worker answered for 3 s"), std::string::npos) << log;
  EXPECT_EQ(log.find("joined"), std::string::npos) << log;
  EXPECT_EQ(log.find("registers"), std::string::npos) << log;
  EXPECT_NE(rogue.err().find("cannot register with coordinator " + CoordinatorAddress()), std::string::npos)
      << rogue.err();
  EXPECT_EQ(rogue.err().find("registered with"), std::string::npos) << rogue.err();
  EXPECT_EQ(rogue.err().find("new problem"), std::string::npos) << "the rogue was sent a batch:\n" << rogue.err();
}

TEST_F(ClusterSecurityTest, StatusWithoutOrWithAWrongTokenIsUnauthenticated) {
  // Waiting for registered workers that never come: the coordinator serves
  // until it is killed.
  std::vector<std::string> flags = Member("node");
  flags.insert(flags.end(), {"--workers", "registered", "--worker-timeout", "60"});
  ChildProcess& coordinator = StartCoordinator("run", flags);
  ASSERT_TRUE(coordinator.running()) << coordinator.err();

  const CommandResult none = Status(Operator(""));
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("refused by the coordinator at " + CoordinatorAddress() +
                          ": this server requires a bearer token and the call carried none"),
            std::string::npos)
      << none.err;
  const CommandResult wrong = Status(Operator("wrong-token"));
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("refused by the coordinator at " + CoordinatorAddress() + ": wrong bearer token"),
            std::string::npos)
      << wrong.err;
  // The coordinator says which code it gave and to whom.
  EXPECT_TRUE(WaitUntil([&] { return coordinator.err().find("refused a call from ipv4:127.0.0.1:") != std::string::npos; },
                        seconds(5)))
      << coordinator.err();
  const CommandResult right = Status(Operator());
  ASSERT_EQ(right.exit_code, 0) << right.err;
  const nlohmann::json status = nlohmann::json::parse(right.out);
  EXPECT_EQ(status["state"], "waiting_for_workers");
  // Health stays open to probes without a token (mutual TLS still applies).
  const CommandResult health = RunBinary("neuroaction-health", "--timeout 5s " + Operator("") + " " + CoordinatorAddress());
  EXPECT_EQ(health.exit_code, 0) << health.err;
}

TEST_F(ClusterSecurityTest, AWorkerWithoutTheTokenCannotRegisterAndNeverGetsABatch) {
  std::vector<std::string> flags = Member("node");
  flags.insert(flags.end(), {"--workers", "registered", "--worker-timeout", "60"});
  ChildProcess& coordinator = StartCoordinator("run", flags);
  std::vector<std::string> impostor_flags = Member("node", "wrong-token");
  impostor_flags.insert(impostor_flags.end(), {"--coordinator", CoordinatorAddress()});
  ChildProcess& impostor = StartWorker(1, impostor_flags);

  EXPECT_TRUE(WaitUntil(
      [&] { return impostor.err().find("cannot register with coordinator") != std::string::npos; }, seconds(10)))
      << impostor.err();
  EXPECT_NE(impostor.err().find("wrong bearer token"), std::string::npos) << impostor.err();
  const CommandResult status = Status(Operator());
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const nlohmann::json run = nlohmann::json::parse(status.out);
  EXPECT_EQ(run["state"], "waiting_for_workers");
  EXPECT_TRUE(run["workers"].empty()) << run.dump();
  EXPECT_EQ(coordinator.err().find("registers"), std::string::npos) << coordinator.err();
  EXPECT_EQ(impostor.err().find("new problem"), std::string::npos) << impostor.err();
}

TEST_F(ClusterSecurityTest, ANonLoopbackListenWithoutTlsNeedsInsecure) {
  const CommandResult worker = RunBinary("neuroaction-worker", "--listen 0.0.0.0:0");
  EXPECT_EQ(worker.exit_code, 2);
  EXPECT_EQ(worker.err,
            "neuroaction-worker: --listen 0.0.0.0:0 is not a loopback address and would serve plaintext: give "
            "--tls-cert FILE --tls-key FILE (and --tls-ca FILE for mutual TLS), or --insecure to serve it unencrypted "
            "anyway (see --help)\n");
  const CommandResult coordinator =
      RunBinary("neuroaction-coordinator", "--out " + Path("run") + " --listen [::]:0");
  EXPECT_EQ(coordinator.exit_code, 2);
  EXPECT_EQ(coordinator.err,
            "neuroaction-coordinator: --listen [::]:0 is not a loopback address and would serve plaintext: give "
            "--tls-cert FILE --tls-key FILE (and --tls-ca FILE for mutual TLS), or --insecure to serve it unencrypted "
            "anyway\n");
  EXPECT_FALSE(std::filesystem::exists(Path("run"))) << "refused before the run directory was made";

  ChildProcess& insecure = Start("insecure", {kBin + "/neuroaction-worker", "--listen", "0.0.0.0:0", "--insecure"});
  EXPECT_TRUE(WaitUntil([&] { return insecure.err().find("listening on 0.0.0.0:") != std::string::npos; }, seconds(10)))
      << insecure.err();
  EXPECT_NE(insecure.err().find("serving 0.0.0.0:0 in plaintext (--insecure)"), std::string::npos) << insecure.err();
  insecure.Signal(SIGTERM);
  EXPECT_EQ(insecure.Wait(std::chrono::milliseconds(10000)), 0) << insecure.err();
}

}  // namespace
