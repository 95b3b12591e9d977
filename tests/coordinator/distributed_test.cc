// The distributed mode with real processes on loopback: neuroaction-worker
// processes, a neuroaction-coordinator that farms the episodes out to them,
// and neuroaction-status asking it how the run goes. Whatever happens to the
// workers, the run directory must be the embedded run's, timings aside.
// Every process is killed in teardown (ChildProcess), every wait is bounded.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"
#include "tests/support/ports.h"
#include "tests/support/run_directory.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::ChildProcess;
using neuroaction::testing::CommandResult;
using neuroaction::testing::ReadText;
using neuroaction::testing::WaitUntil;
using std::chrono::milliseconds;
using std::chrono::seconds;

// 4 generations of 10: seconds of work.
constexpr char kSmallRun[] = R"({"population": 10, "evaluations": 40, "seed": 3, "test_seeds": 5})";
// 30 generations of 20 (seconds on one core): long enough to kill, freeze and
// add workers while it runs.
constexpr char kLongerRun[] = R"({"population": 20, "evaluations": 600, "seed": 5, "test_seeds": 3})";

const std::string kBin = NEUROACTION_BIN_DIR;

class DistributedTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    base_port_ = neuroaction::testing::FreePortRange(8);
    ASSERT_NE(base_port_, 0) << "no 8 free ports on 127.0.0.1";
  }

  std::string Address(int index) const { return "127.0.0.1:" + std::to_string(base_port_ + index); }
  // Port 0 of the range: the coordinator's --listen.
  std::string CoordinatorAddress() const { return Address(0); }

  // Worker `index` (1..7) listening on Address(index), with extra flags.
  ChildProcess& StartWorker(int index, int threads, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {kBin + "/neuroaction-worker", "--listen", Address(index), "--threads",
                                     std::to_string(threads)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const std::string name = "worker" + std::to_string(index);
    processes_.push_back(std::make_unique<ChildProcess>(argv, Path(name + ".out"), Path(name + ".err")));
    ChildProcess& worker = *processes_.back();
    EXPECT_TRUE(WaitUntil([&] { return !neuroaction::testing::PortIsFree(base_port_ + index) || !worker.running(); },
                          seconds(10)))
        << "worker " << index << " does not listen: " << worker.err();
    return worker;
  }

  ChildProcess& StartCoordinator(const std::string& config, const std::string& out, std::vector<std::string> flags) {
    std::vector<std::string> argv = {kBin + "/neuroaction-coordinator", "--config", Write("config.json", config),
                                     "--out", Path(out)};
    argv.insert(argv.end(), flags.begin(), flags.end());
    processes_.push_back(std::make_unique<ChildProcess>(argv, Path("coordinator.out"), Path("coordinator.err")));
    return *processes_.back();
  }

  // The embedded run of `config` into `out` (the reference).
  void RunEmbedded(const std::string& config, const std::string& out) {
    const CommandResult run = RunBinary("neuroaction-coordinator", "--config " + Write("embedded.json", config) +
                                                                       " --out " + Path(out) + " --local-workers 2");
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }

  // The coordinator's status as JSON through neuroaction-status (null when
  // it does not answer).
  nlohmann::json Status() const {
    const CommandResult status = RunBinary("neuroaction-status", "--coordinator " + CoordinatorAddress() + " --json");
    if (status.exit_code != 0) return nullptr;
    return nlohmann::json::parse(status.out, nullptr, /*allow_exceptions=*/false);
  }

  // Polls the status until `condition` holds (false after `limit`).
  bool WaitForStatus(const std::function<bool(const nlohmann::json&)>& condition, milliseconds limit) const {
    return WaitUntil(
        [&] {
          const nlohmann::json status = Status();
          return status.is_object() && condition(status);
        },
        limit);
  }

  static const nlohmann::json* FindWorker(const nlohmann::json& status, const std::string& address) {
    for (const nlohmann::json& worker : status["workers"]) {
      if (worker["address"] == address) return &worker;
    }
    return nullptr;
  }

  // The coordinator's exit code within `limit` (fails the test on a hang).
  int Finish(ChildProcess& coordinator, seconds limit) {
    const std::optional<int> code = coordinator.Wait(limit);
    EXPECT_TRUE(code.has_value()) << "the coordinator did not finish within " << limit.count()
                                  << " s; its log:\n" << coordinator.err();
    return code.value_or(-2);
  }

  int base_port_ = 0;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(DistributedTest, EmbeddedOneWorkerAndThreeWorkersGiveTheSameRunDirectory) {
  RunEmbedded(kSmallRun, "embedded");

  StartWorker(1, 2);
  ChildProcess& one = StartCoordinator(kSmallRun, "one", {"--workers", Address(1)});
  ASSERT_EQ(Finish(one, seconds(60)), 0) << one.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("one"), Path("embedded"));
  EXPECT_EQ(neuroaction::testing::WorkersInRunStore(Path("one")), 1);

  StartWorker(2, 1);
  StartWorker(3, 1);
  ChildProcess& three =
      StartCoordinator(kSmallRun, "three", {"--workers", Address(1) + "," + Address(2) + "," + Address(3)});
  ASSERT_EQ(Finish(three, seconds(60)), 0) << three.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("three"), Path("embedded"));
  EXPECT_GE(neuroaction::testing::WorkersInRunStore(Path("three")), 2);
  for (int index : {1, 2, 3}) {
    EXPECT_NE(three.err().find("worker " + Address(index) + " joined"), std::string::npos) << three.err();
  }
}

// `neuroaction experiment` takes the coordinator's worker flags: a suite run
// on workers (its MOEA runs and the baseline's scoring) writes exactly the
// files of the suite run on local threads.
TEST_F(DistributedTest, ASuiteOnWorkersWritesTheEmbeddedSuitesFiles) {
  const std::string suite = Write("suite.json", R"({"name": "tiny", "seed": 11, "runs": 2, "algorithms": ["nsga2"],
    "experiment": {"population": 6, "evaluations": 18, "test_seeds": 3},
    "baseline": {"weight_vectors": 3, "batch_episodes": 2}})");
  const CommandResult embedded =
      RunBinary("neuroaction", "experiment --suite " + suite + " --out " + Path("embedded") + " --local-workers 2");
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

  StartWorker(1, 1);
  StartWorker(2, 1);
  const CommandResult distributed = RunBinary(
      "neuroaction", "experiment --suite " + suite + " --out " + Path("distributed") + " --workers " + Address(1) + "," +
                         Address(2));
  ASSERT_EQ(distributed.exit_code, 0) << distributed.err;
  EXPECT_NE(distributed.err.find("evaluation on workers (" + Address(1) + "," + Address(2) + ")"), std::string::npos)
      << distributed.err;
  for (const char* run : {"runs/nsga2/seed-0", "runs/nsga2/seed-1", "baseline/morl-pg/seed-0", "baseline/morl-pg/seed-1"}) {
    SCOPED_TRACE(run);
    neuroaction::testing::ExpectSameRunDirectory(Path("distributed") + "/" + run, Path("embedded") + "/" + run);
  }
  EXPECT_GE(neuroaction::testing::WorkersInRunStore(Path("distributed") + "/runs/nsga2/seed-0"), 1);

  // A bad worker list is refused before anything is written.
  const CommandResult bad =
      RunBinary("neuroaction", "experiment --suite " + suite + " --out " + Path("bad") + " --workers ,");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_FALSE(fs::exists(Path("bad")));
}

TEST_F(DistributedTest, AWorkerKilledAndAnotherFrozenMidGenerationChangeNothing) {
  RunEmbedded(kLongerRun, "embedded");
  StartWorker(1, 1);
  ChildProcess& killed = StartWorker(2, 1);
  ChildProcess& frozen = StartWorker(3, 1);
  ChildProcess& coordinator = StartCoordinator(
      kLongerRun, "run",
      {"--workers", Address(1) + "," + Address(2) + "," + Address(3), "--listen", CoordinatorAddress(),
       "--batch-timeout", "3"});

  // Each blow lands while the worker holds a batch of a generation of the
  // loop (past the first, before the last).
  int blows_in_loop = 0;
  auto busy_in_later_generation = [&](int index) {
    return [this, index, &blows_in_loop](const nlohmann::json& status) {
      const nlohmann::json* worker = FindWorker(status, Address(index));
      const int generation = status["generation"].get<int>();
      if (generation < 2 || worker == nullptr || (*worker)["in_flight"].get<int>() == 0) return false;
      if (generation < status["generations"].get<int>()) ++blows_in_loop;
      return true;
    };
  };
  ASSERT_TRUE(WaitForStatus(busy_in_later_generation(3), seconds(30))) << coordinator.err();
  frozen.Signal(SIGSTOP);
  ASSERT_TRUE(WaitForStatus(busy_in_later_generation(2), seconds(30))) << coordinator.err();
  killed.Signal(SIGKILL);
  ASSERT_EQ(Finish(coordinator, seconds(120)), 0) << coordinator.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("run"), Path("embedded"));
  const nlohmann::json summary = nlohmann::json::parse(ReadText(Path("run") + "/summary.json"));
  EXPECT_EQ(summary["evaluations"], 600) << "nothing lost, nothing counted twice";
  EXPECT_EQ(neuroaction::testing::Rows(fs::path(Path("run")) / "run.sqlite", "SELECT COUNT(*) FROM evaluations"),
            std::vector<std::string>{"i600|"});
  EXPECT_GE(neuroaction::testing::WorkersInRunStore(Path("run")), 2);
  EXPECT_EQ(blows_in_loop, 2) << "a worker was hit only after the generation loop";
  const std::string log = coordinator.err();
  EXPECT_NE(log.find("worker " + Address(2) + " failed"), std::string::npos) << log;
  EXPECT_NE(log.find("to other workers"), std::string::npos) << log;
  // Timed out, copied as late, or copied while it waited behind the frozen
  // worker's running batch (the original is then cancelled, blamelessly).
  EXPECT_TRUE(log.find("worker " + Address(3) + " failed") != std::string::npos ||
              log.find("is late; a copy goes to") != std::string::npos ||
              log.find("waits behind others; a copy goes to idle") != std::string::npos)
      << "the frozen worker's batch was neither timed out nor copied:\n"
      << log;
}

TEST_F(DistributedTest, AWorkerStartedWithCoordinatorJoinsARunningExperiment) {
  RunEmbedded(kLongerRun, "embedded");
  StartWorker(1, 1);
  ChildProcess& coordinator =
      StartCoordinator(kLongerRun, "run", {"--workers", Address(1), "--listen", CoordinatorAddress()});
  ASSERT_TRUE(WaitForStatus([](const nlohmann::json& status) { return status["generation"].get<int>() >= 2; },
                            seconds(30)))
      << coordinator.err();
  StartWorker(2, 1, {"--coordinator", CoordinatorAddress()});
  EXPECT_TRUE(WaitForStatus(
      [&](const nlohmann::json& status) {
        const nlohmann::json* joined = FindWorker(status, Address(2));
        return joined != nullptr && (*joined)["completed"].get<int>() > 0;
      },
      seconds(30)))
      << "the registered worker never answered a batch:\n"
      << coordinator.err();
  ASSERT_EQ(Finish(coordinator, seconds(120)), 0) << coordinator.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("run"), Path("embedded"));
  EXPECT_NE(coordinator.err().find("worker " + Address(2) + " registers"), std::string::npos) << coordinator.err();
  EXPECT_NE(coordinator.err().find("worker " + Address(2) + " joined"), std::string::npos) << coordinator.err();
}

TEST_F(DistributedTest, ACoordinatorKilledMidRunResumesOnTheWorkersToTheSameRunDirectory) {
  RunEmbedded(kLongerRun, "embedded");
  StartWorker(1, 1);
  StartWorker(2, 1);
  const std::string workers = Address(1) + "," + Address(2);
  ChildProcess& killed =
      StartCoordinator(kLongerRun, "run", {"--workers", workers, "--listen", CoordinatorAddress()});
  ASSERT_TRUE(WaitForStatus([](const nlohmann::json& status) { return status["checkpoint_generation"] >= 3; },
                            seconds(60)))
      << killed.err();
  killed.Signal(SIGKILL);
  ASSERT_EQ(Finish(killed, seconds(10)), -1);
  ASSERT_FALSE(fs::exists(Path("run") + "/summary.json")) << "the run ended before it was killed";

  // The resumed run takes its experiment from run.sqlite: no --config, no --out.
  processes_.push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{kBin + "/neuroaction-coordinator", "--resume", Path("run"), "--workers", workers},
      Path("resumed.out"), Path("resumed.err")));
  ChildProcess& resumed = *processes_.back();
  ASSERT_EQ(Finish(resumed, seconds(120)), 0) << resumed.err();
  EXPECT_NE(resumed.err().find("resuming after generation"), std::string::npos) << resumed.err();
  neuroaction::testing::ExpectSameRunDirectory(Path("run"), Path("embedded"));
  EXPECT_GE(neuroaction::testing::WorkersInRunStore(Path("run")), 1);
}

TEST_F(DistributedTest, StatusClientShowsALiveRunAsATableAndAsJson) {
  StartWorker(1, 1);
  // Far more work than the test waits for; SIGTERM ends it.
  ChildProcess& coordinator =
      StartCoordinator(R"({"population": 10, "evaluations": 100000, "seed": 1, "test_seeds": 2})", "run",
                       {"--workers", Address(1), "--listen", CoordinatorAddress()});
  // Generation 2: the ETA is the mean of the generations after the first this
  // process saw end, so it is 0 until then (a wait for generation 1 failed
  // the eta_seconds check below under ThreadSanitizer's slower run).
  ASSERT_TRUE(WaitForStatus([](const nlohmann::json& status) { return status["generation"].get<int>() >= 2; },
                            seconds(30)))
      << coordinator.err();

  const CommandResult table = RunBinary("neuroaction-status", "--coordinator " + CoordinatorAddress());
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("state       running"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("nsga2"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("of 100000"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find(Address(1)), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("in_flight"), std::string::npos) << table.out;

  const CommandResult json = RunBinary("neuroaction-status", "--coordinator " + CoordinatorAddress() + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json status = nlohmann::json::parse(json.out);
  std::vector<std::string> keys;
  for (const auto& [key, value] : status.items()) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"algorithm", "checkpoint_generation", "eta_seconds", "evaluations",
                                            "evaluations_budget", "front_size", "generation", "generations",
                                            "hypervolume", "run_id", "state", "workers"}));
  EXPECT_EQ(status["state"], "running");
  EXPECT_EQ(status["algorithm"], "nsga2");
  EXPECT_EQ(status["generations"], 10000);
  EXPECT_EQ(status["evaluations_budget"], 100000);
  EXPECT_GE(status["generation"].get<int>(), 2);
  EXPECT_EQ(status["evaluations"].get<int>() % 10, 0);
  EXPECT_GE(status["evaluations"].get<int>(), 20);
  EXPECT_TRUE(status["hypervolume"].is_number());
  EXPECT_GE(status["front_size"].get<int>(), 1);
  EXPECT_GT(status["eta_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(status["checkpoint_generation"].is_number_integer());
  EXPECT_TRUE(status["run_id"].is_string());
  EXPECT_FALSE(status["run_id"].get<std::string>().empty());
  ASSERT_EQ(status["workers"].size(), 1u);
  const nlohmann::json& worker = status["workers"][0];
  std::vector<std::string> worker_keys;
  for (const auto& [key, value] : worker.items()) worker_keys.push_back(key);
  std::sort(worker_keys.begin(), worker_keys.end());
  EXPECT_EQ(worker_keys, (std::vector<std::string>{"address", "completed", "evaluations_per_s", "failed", "in_flight",
                                                   "state", "threads"}));
  EXPECT_EQ(worker["address"], Address(1));
  EXPECT_TRUE(worker["state"] == "busy" || worker["state"] == "idle") << worker;
  EXPECT_EQ(worker["threads"], 1);
  EXPECT_GE(worker["completed"].get<int>(), 10);
  EXPECT_EQ(worker["failed"], 0);
  EXPECT_GT(worker["evaluations_per_s"].get<double>(), 0.0);
  EXPECT_TRUE(worker["in_flight"].is_number_integer());

  // SIGTERM: the run stops, says so and exits non-zero.
  coordinator.Signal(SIGTERM);
  EXPECT_EQ(Finish(coordinator, seconds(20)), 1) << coordinator.err();
  EXPECT_NE(coordinator.err().find("interrupted by SIGTERM"), std::string::npos) << coordinator.err();
  EXPECT_NE(coordinator.err().find("resume with --resume"), std::string::npos) << coordinator.err();
}

TEST_F(DistributedTest, SigtermEndsAnEmbeddedRunOnceTheGenerationInProgressIsDone) {
  ChildProcess& coordinator = StartCoordinator(R"({"population": 10, "evaluations": 100000, "seed": 1, "test_seeds": 2})",
                                               "run", {"--local-workers", "1"});
  ASSERT_TRUE(WaitUntil([&] { return coordinator.err().find("generation 2/") != std::string::npos; }, seconds(30)))
      << coordinator.err();
  coordinator.Signal(SIGTERM);
  EXPECT_EQ(Finish(coordinator, seconds(20)), 1) << coordinator.err();
  const std::string log = coordinator.err();
  EXPECT_NE(log.find("interrupted by SIGTERM: finishing the generation in progress"), std::string::npos) << log;
  EXPECT_NE(log.find("resume with --resume " + Path("run")), std::string::npos) << log;
  // The run stopped before its end, with its generations committed.
  EXPECT_FALSE(fs::exists(Path("run") + "/summary.json")) << log;
  const std::vector<std::string> committed =
      neuroaction::testing::Rows(fs::path(Path("run")) / "run.sqlite", "SELECT generation >= 2 FROM checkpoint");
  EXPECT_EQ(committed, std::vector<std::string>{"i1|"}) << log;
}

TEST_F(DistributedTest, WithNoWorkerTheRunFailsAfterTheTimeoutSayingWhy) {
  // Nothing listens on Address(1).
  const auto start = std::chrono::steady_clock::now();
  ChildProcess& coordinator =
      StartCoordinator(kSmallRun, "run", {"--workers", Address(1), "--worker-timeout", "2"});
  EXPECT_EQ(Finish(coordinator, seconds(30)), 1);
  const double seconds_taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(seconds_taken, 2.0);
  EXPECT_LT(seconds_taken, 20.0);
  const std::string log = coordinator.err();
  EXPECT_NE(log.find("waiting for workers"), std::string::npos) << log;
  EXPECT_NE(log.find("no worker answered for 2 s"), std::string::npos) << log;
  EXPECT_NE(log.find(Address(1) + " failed"), std::string::npos) << log;
  EXPECT_NE(log.find("start workers (or fix --workers) and resume with --resume"), std::string::npos) << log;
}

}  // namespace
