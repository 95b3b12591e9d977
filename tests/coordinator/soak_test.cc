// The soak of the distributed service: one long-lived `neuroaction
// experiment` process runs a suite of many short runs on three workers while
// a fault injector, on a seeded schedule, hits one worker at a time: kills it
// (SIGKILL, restarted after a pause), restarts it (SIGTERM, a graceful exit,
// started again), freezes it (SIGSTOP, SIGCONT after a pause, often longer
// than the batch deadline), freezes all three at once (a blackout: the run
// waits for workers) and, with the workers on other "hosts" (network
// namespaces), cuts one off (link down, up after a pause). Every run must end
// with the files of its embedded twin (the same suite on local threads),
// every generation must hold each of its candidates exactly once in
// run.sqlite, and the suite process's memory (VmRSS) must stay flat from the
// first quarter of the soak to the last.
//
// The ctest size is about a minute per test. The longer soak of
// docs/benchmarks.md is the same code with NEUROACTION_SOAK_RUNS (runs per
// test, default 24) and NEUROACTION_SOAK_SEED (the schedule's and suite's
// seed, default 1) set; NEUROACTION_SOAK_LOG=FILE keeps the suite's log.
#include <signal.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"
#include "tests/support/network_namespaces.h"
#include "tests/support/ports.h"
#include "tests/support/run_directory.h"

namespace {

namespace fs = std::filesystem;
using neuroaction::testing::ChildProcess;
using neuroaction::testing::CommandResult;
using neuroaction::testing::WaitUntil;
using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

const std::string kBin = NEUROACTION_BIN_DIR;
constexpr int kWorkers = 3;
// A frozen or cut-off worker's batch is re-sent after this many seconds.
constexpr char kBatchTimeout[] = "1";

enum Fault { kKill, kRestart, kFreeze, kBlackout, kCut, kFaultKinds };
constexpr std::array<const char*, kFaultKinds> kFaultNames = {"kill", "restart", "freeze", "blackout", "cut"};

int EnvInt(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::atoi(value) : fallback;
}

// The process's resident set in kB, from /proc/PID/status (nullopt once it is gone).
std::optional<int64_t> ResidentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6));
  }
  return std::nullopt;
}

int64_t Median(std::vector<int64_t> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

class SoakTest : public neuroaction::testing::BinaryTest {
 protected:
  struct Worker {
    std::vector<std::string> argv;
    std::string ip;
    int port = 0;
    int starts = 0;
    std::unique_ptr<ChildProcess> process;
  };

  void TearDown() override {
    workers_.clear();  // kills them
    hosts_.reset();    // deletes the namespaces, if any
    BinaryTest::TearDown();
  }

  // Workers on loopback ports.
  void MakeLoopbackWorkers() {
    const int base = neuroaction::testing::FreePortRange(kWorkers);
    ASSERT_NE(base, 0) << "no free ports on 127.0.0.1";
    for (int w = 0; w < kWorkers; ++w) AddWorker({}, "127.0.0.1", base + w, {});
  }

  // Workers on hosts of their own (skips where namespaces cannot be made).
  void MakeNamespaceWorkers() {
    std::string why;
    hosts_ = neuroaction::testing::NamespaceHosts::Make(kWorkers, dir_, why);
    if (hosts_ == nullptr) GTEST_SKIP() << why;
    // A veth address: plaintext off loopback needs --insecure.
    for (int w = 0; w < kWorkers; ++w) AddWorker(hosts_->Exec(w + 1), hosts_->Ip(w + 1), 50051, {"--insecure"});
  }

  void AddWorker(std::vector<std::string> prefix, const std::string& ip, int port, std::vector<std::string> extra) {
    Worker worker;
    worker.argv = std::move(prefix);
    worker.argv.insert(worker.argv.end(), {kBin + "/neuroaction-worker", "--listen", ip + ":" + std::to_string(port),
                                           "--threads", "1"});
    worker.argv.insert(worker.argv.end(), extra.begin(), extra.end());
    worker.ip = ip;
    worker.port = port;
    workers_.push_back(std::move(worker));
  }

  std::string WorkerList() const {
    std::string list;
    for (const Worker& worker : workers_) list += (list.empty() ? "" : ",") + worker.ip + ":" + std::to_string(worker.port);
    return list;
  }

  void StartWorker(Worker& worker) {
    const std::string name = "worker-" + std::to_string(worker.port) + "-" + worker.ip + "-" +
                             std::to_string(worker.starts++);
    worker.process = std::make_unique<ChildProcess>(worker.argv, Path(name + ".out"), Path(name + ".err"));
    EXPECT_TRUE(WaitUntil(
        [&] { return neuroaction::testing::Accepts(worker.ip, worker.port) || !worker.process->running(); },
        seconds(10)))
        << "worker " << worker.ip << ":" << worker.port << " does not listen: " << worker.process->err();
  }

  // Sleeps up to `duration`, less once `stop` is set.
  static void Pause(double duration, const std::atomic<bool>& stop) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration));
    while (!stop && Clock::now() < until) std::this_thread::sleep_for(milliseconds(10));
  }

  // Hits one worker at a time (or all, a blackout) until `stop`: the kinds in `kinds` in seeded
  // shuffled rounds (so every kind comes up), on a seeded worker, held for
  // 0.2-2 s, then 0.05-0.5 s of peace. Counts what it did in faults_.
  void InjectFaults(const std::vector<Fault>& kinds, uint64_t seed, const std::atomic<bool>& stop) {
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<size_t> pick_worker(0, workers_.size() - 1);
    std::uniform_real_distribution<double> hold(0.2, 2.0);
    std::uniform_real_distribution<double> peace(0.05, 0.5);
    std::vector<Fault> round;
    Pause(0.5, stop);  // the first run starts
    while (!stop) {
      if (round.empty()) {
        round = kinds;
        std::shuffle(round.begin(), round.end(), random);
      }
      const Fault fault = round.back();
      round.pop_back();
      Worker& worker = workers_[pick_worker(random)];
      const double held = hold(random);
      ++faults_[fault];
      switch (fault) {
        case kKill:
          worker.process->Signal(SIGKILL);
          worker.process->Kill();  // reaps it
          Pause(held, stop);
          StartWorker(worker);
          break;
        case kRestart: {
          worker.process->Signal(SIGTERM);
          const std::optional<int> code = worker.process->Wait(seconds(30));
          EXPECT_EQ(code, std::optional<int>(0)) << "a worker's graceful shutdown: " << worker.process->err();
          StartWorker(worker);
          break;
        }
        case kFreeze:
          worker.process->Signal(SIGSTOP);
          Pause(held, stop);
          worker.process->Signal(SIGCONT);
          break;
        case kBlackout:
          for (Worker& each : workers_) each.process->Signal(SIGSTOP);
          Pause(held, stop);
          for (Worker& each : workers_) each.process->Signal(SIGCONT);
          break;
        case kCut: {
          const int host = static_cast<int>(&worker - workers_.data()) + 1;
          const CommandResult down = hosts_->SetLink(host, /*up=*/false);
          EXPECT_EQ(down.exit_code, 0) << down.err;
          Pause(held, stop);
          const CommandResult up = hosts_->SetLink(host, /*up=*/true);
          EXPECT_EQ(up.exit_code, 0) << up.err;
          break;
        }
        case kFaultKinds:
          break;
      }
      Pause(peace(random), stop);
    }
  }

  // The soak: the suite embedded, then on the workers under `kinds` of
  // faults, compared run by run; figures on stdout (and as test properties).
  void Soak(const std::vector<Fault>& kinds) {
    const int runs = std::max(4, EnvInt("NEUROACTION_SOAK_RUNS", 24));
    const int seed = EnvInt("NEUROACTION_SOAK_SEED", 1);
    // 8 generations of 10 (a third of a second on one core): faults land
    // mid-generation as often as between runs. 13 test seeds: each front
    // member's test re-evaluation goes out as two chunks (of 7 and 6 seeds,
    // coordinator/episode_chunks.h) that faults may part.
    const std::string suite =
        Write("soak.json", R"({"name": "soak", "seed": )" + std::to_string(seed * 1000) + R"(, "runs": )" +
                               std::to_string(runs / 2) + R"(, "algorithms": ["nsga2", "moead"],
          "experiment": {"population": 10, "evaluations": 80, "test_seeds": 13}})");
    const CommandResult embedded =
        RunTool("experiment --suite " + suite + " --out " + Path("embedded") + " --local-workers 2");
    ASSERT_EQ(embedded.exit_code, 0) << embedded.err;

    for (Worker& worker : workers_) StartWorker(worker);
    ASSERT_FALSE(HasFailure());
    const auto start = Clock::now();
    ChildProcess suite_process({kBin + "/neuroaction", "experiment", "--suite", suite, "--out", Path("distributed"),
                                "--workers", WorkerList(), "--batch-timeout", kBatchTimeout},
                               Path("suite.out"), Path("suite.err"));
    std::atomic<bool> stop = false;
    std::thread injector([&] { InjectFaults(kinds, static_cast<uint64_t>(seed), stop); });

    // Memory every 100 ms while it runs; a hang fails the test, bounded.
    std::vector<std::pair<double, int64_t>> resident;  // (seconds, kB)
    const auto limit = seconds(60 + 10 * runs);
    std::optional<int> code;
    while (!(code = suite_process.Wait(milliseconds(100))) && Clock::now() - start < limit) {
      const std::optional<int64_t> kb = ResidentKb(suite_process.pid());
      if (kb) resident.emplace_back(std::chrono::duration<double>(Clock::now() - start).count(), *kb);
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    stop = true;
    injector.join();
    const std::string log = suite_process.err();
    if (const char* keep = std::getenv("NEUROACTION_SOAK_LOG"); keep != nullptr && *keep != '\0') {
      std::ofstream(keep, std::ios::binary) << log;
    }
    ASSERT_TRUE(code.has_value()) << "the suite did not finish within " << limit.count() << " s; its log:\n" << log;
    ASSERT_EQ(*code, 0) << log;

    // Every run is its embedded twin's, and whole.
    neuroaction::testing::ExpectSameRunDirectory(Path("distributed"), Path("embedded"));
    int checked = 0;
    for (const std::string& file : neuroaction::testing::RunFiles(Path("distributed"))) {
      if (fs::path(file).filename() != "run.sqlite") continue;
      const fs::path run = fs::path(Path("distributed")) / file;
      SCOPED_TRACE(run.parent_path().string());
      neuroaction::testing::ExpectEveryCandidateOnce(run.parent_path());
      EXPECT_GE(neuroaction::testing::WorkersInRunStore(run.parent_path()), 1);
      ++checked;
    }
    EXPECT_EQ(checked, runs / 2 * 2) << "run directories of the suite";

    // The faults did reach the runs: batches failed, at their deadline
    // (frozen, cut off) or at once (gone), and went to other workers unless
    // copies there (for an idle worker, or a straggler's) already held them.
    int failed = 0;
    int resent = 0;
    int late = 0;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("batch ") == std::string::npos || line.find(" failed (") == std::string::npos) continue;
      ++failed;
      if (line.find("to other workers") != std::string::npos) ++resent;
      if (line.find("DEADLINE_EXCEEDED") != std::string::npos) ++late;
    }
    EXPECT_GT(failed, 0) << "no batch failed; the faults missed the runs:\n" << log;

    // Memory: the median of the last quarter's samples against the first's.
    std::vector<int64_t> first;
    std::vector<int64_t> last;
    for (const auto& [at, kb] : resident) {
      if (at < wall / 4) first.push_back(kb);
      if (at >= wall * 3 / 4) last.push_back(kb);
    }
    ASSERT_FALSE(first.empty() || last.empty()) << resident.size() << " samples";
    const int64_t first_kb = Median(first);
    const int64_t last_kb = Median(last);
    int64_t peak_kb = 0;
    for (const auto& sample : resident) peak_kb = std::max(peak_kb, sample.second);

    std::ostringstream figures;
    figures << "soak: " << checked << " runs in " << wall << " s on " << kWorkers << " workers (seed " << seed
            << "), faults:";
    for (Fault kind : kinds) figures << " " << kFaultNames[kind] << " " << faults_[kind];
    figures << "; batches failed " << failed << " (" << late << " at their deadline), re-sent " << resent
            << "; VmRSS median first quarter " << first_kb
            << " kB, last quarter " << last_kb << " kB, peak " << peak_kb << " kB (" << resident.size()
            << " samples)";
    std::cout << figures.str() << std::endl;
    RecordProperty("figures", figures.str());
    for (Fault kind : kinds) EXPECT_GT(faults_[kind], 0) << kFaultNames[kind] << " never came up";
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    // A sanitizer's quarantine and shadow memory grow by design; there its
    // leak checker judges the suite process at exit (the exit code above).
#else
    // Flat: growth within 10% or 4 MB, whichever is larger.
    EXPECT_LE(last_kb - first_kb, std::max<int64_t>(4096, first_kb / 10)) << figures.str();
#endif
  }

  std::unique_ptr<neuroaction::testing::NamespaceHosts> hosts_;
  std::vector<Worker> workers_;
  std::array<int, kFaultKinds> faults_{};
};

TEST_F(SoakTest, RunsOnLoopbackWorkersKilledRestartedAndFrozenEndAsTheirEmbeddedTwins) {
  MakeLoopbackWorkers();
  Soak({kKill, kRestart, kFreeze, kBlackout});
}

TEST_F(SoakTest, RunsOnWorkersOnOtherHostsAlsoCutOffEndAsTheirEmbeddedTwins) {
  MakeNamespaceWorkers();
  if (IsSkipped()) return;
  Soak({kKill, kRestart, kFreeze, kBlackout, kCut});
}

}  // namespace
