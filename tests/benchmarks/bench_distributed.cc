// What distributing the episodes costs (docs/benchmarks.md, "Distributed
// evaluation"). This process is the coordinator: it runs the whole experiment
// (generation loop and test re-evaluation) in-process, once on a
// LocalEvaluator and once on a RemoteEvaluator whose workers are
// neuroaction-worker processes on loopback, with the same number of
// evaluation threads, the runs interleaved so that load drift hits both.
//
//   overhead   embedded T threads vs 1 worker x T threads vs T workers x 1
//              thread, at the paper's settings and at population 500: wall
//              time (median), ratio to embedded, per-batch round trip minus
//              the worker's own time, request building and answer decoding
//              per candidate, worker utilisation (worker CPU / (wall x its
//              threads)), and the same front;
//   scaling    1 -> 2 worker processes of 1 thread each;
//   coordinator  its own CPU per evaluation with many light workers (a
//              one-step episode, 1 thread each) on a fixed batch, no MOEA,
//              and the bytes on the wire per candidate.
//
//   Each configuration's wall time is also split into the time inside
//   Evaluate calls and the loop's own work, and the remote ones are compared
//   call by call with the embedded run of the same repetition (per training
//   call, and the test re-evaluation), so that an overhead can be placed.
//
//   bench_distributed [--threads 2] [--repetitions 3] [--light_workers 64] [--sections overhead,scaling,coordinator]
//                     [--overhead_at paper,500] [--guided_factor 2] [--queue_depth 2]
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/policy/encoding.h"
#include "common/problem/local/local_evaluator.h"
#include "common/wire/candidate_proto.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/remote_evaluator.h"
#include "spdlog/spdlog.h"
#include "tests/support/ports.h"

ABSL_FLAG(int, threads, 2, "Evaluation threads in every configuration");
ABSL_FLAG(int, repetitions, 3, "Runs per configuration (interleaved); medians are reported");
ABSL_FLAG(int, light_workers, 64, "Worker processes for the coordinator-cost section");
ABSL_FLAG(std::string, sections, "overhead,scaling,coordinator", "Which sections to run");
ABSL_FLAG(std::string, overhead_at, "paper,500",
          "Overhead settings: 'paper' (population 50, 1000 evaluations) and/or '500' (population 500, 5000 "
          "evaluations)");
ABSL_FLAG(double, guided_factor, neuroaction::coordinator::SchedulerOptions{}.guided_factor,
          "The remote evaluator's guided factor (a batch is the pending rows x its threads / (this x all threads))");
ABSL_FLAG(int, queue_depth, neuroaction::coordinator::PoolOptions{}.queue_depth, "Batches in flight per worker");
ABSL_FLAG(std::string, bin, "", "Folder with neuroaction-worker; default: this program's folder");

namespace {

namespace coordinator = neuroaction::coordinator;
namespace problem = neuroaction::problem;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// utime + stime of another process, from /proc/PID/stat.
double ChildCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t paren = text.rfind(')');
  if (paren == std::string::npos) return 0;
  std::istringstream fields(text.substr(paren + 2));
  std::string field;
  double ticks = 0;
  for (int i = 3; fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
    if (i == 15) break;
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Worker processes on 127.0.0.1, killed and reaped when this goes away.
class WorkerProcesses {
 public:
  WorkerProcesses(const std::string& bin, int count, int threads) {
    int port = 41000 + static_cast<int>(::getpid() % 1000) * 16;
    for (int i = 0; i < count; ++i) {
      while (!neuroaction::testing::PortIsFree(port)) ++port;
      const std::string address = absl::StrCat("127.0.0.1:", port++);
      const pid_t pid = ::fork();
      if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        const std::string worker = bin + "/neuroaction-worker";
        const std::string thread_count = std::to_string(threads);
        ::execl(worker.c_str(), worker.c_str(), "--listen", address.c_str(), "--threads", thread_count.c_str(),
                static_cast<char*>(nullptr));
        ::_exit(127);
      }
      pids_.push_back(pid);
      addresses_.push_back(address);
    }
    // Every worker listens before the run starts.
    for (const std::string& address : addresses_) {
      const int port_number = std::stoi(address.substr(address.rfind(':') + 1));
      for (int tries = 0; tries < 500 && neuroaction::testing::PortIsFree(port_number); ++tries) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }
  ~WorkerProcesses() {
    for (pid_t pid : pids_) ::kill(pid, SIGKILL);
    for (pid_t pid : pids_) ::waitpid(pid, nullptr, 0);
  }
  const std::vector<std::string>& addresses() const { return addresses_; }
  double CpuSeconds() const {
    double total = 0;
    for (pid_t pid : pids_) total += ChildCpuSeconds(pid);
    return total;
  }

 private:
  std::vector<pid_t> pids_;
  std::vector<std::string> addresses_;
};

struct Measurement {
  double wall = 0;
  double evaluate_wall = 0;  // inside Evaluate calls; the rest is the loop's own work
  std::vector<double> calls;  // each Evaluate call's wall seconds
  double coordinator_cpu = 0;
  double worker_cpu = 0;
  coordinator::RemoteEvaluatorStats stats;
  coordinator::ExperimentResult result;
};

// Forwards to another evaluator and adds up the wall time spent inside its
// Evaluate calls, so that a configuration's wall time splits into evaluating
// (where embedded and distributed differ) and the generation loop's own work
// (the same in both).
class TimedEvaluator : public problem::Evaluator {
 public:
  explicit TimedEvaluator(problem::Evaluator& inner) : inner_(inner) {}
  const problem::ProblemSpec& spec() const override { return inner_.spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override {
    const double start = Now();
    absl::StatusOr<problem::BatchEvaluation> result = inner_.Evaluate(decisions, seeds, options);
    const double seconds = Now() - start;
    seconds_ += seconds;
    calls_.push_back(seconds);
    return result;
  }
  double seconds() const { return seconds_; }
  const std::vector<double>& calls() const { return calls_; }

 private:
  problem::Evaluator& inner_;
  double seconds_ = 0;
  std::vector<double> calls_;  // each Evaluate call's wall seconds, in order
};

bool SameFront(const coordinator::ExperimentResult& a, const coordinator::ExperimentResult& b) {
  if (a.front.size() != b.front.size() || a.evaluations != b.evaluations) return false;
  for (size_t i = 0; i < a.front.size(); ++i) {
    if (a.front[i].decision != b.front[i].decision || a.front[i].train_objectives != b.front[i].train_objectives ||
        a.front[i].test_objectives != b.front[i].test_objectives) {
      return false;
    }
  }
  return a.hv_train == b.hv_train && a.hv_test == b.hv_test;
}

// One configuration: embedded (workers == 0) or `workers` processes of
// `threads` each; the workers live as long as the configuration.
class Configuration {
 public:
  Configuration(std::string name, const coordinator::ExperimentSettings& settings, const std::string& bin, int workers,
                int threads)
      : name_(std::move(name)), settings_(settings), workers_(workers), threads_(threads) {
    if (workers == 0) {
      evaluator_ = problem::LocalEvaluator::Create(settings.problem, threads).value();
      return;
    }
    processes_ = std::make_unique<WorkerProcesses>(bin, workers, threads);
    coordinator::RemoteEvaluatorOptions options;
    options.scheduler.guided_factor = absl::GetFlag(FLAGS_guided_factor);
    options.pool.queue_depth = absl::GetFlag(FLAGS_queue_depth);
    remote_ = coordinator::RemoteEvaluator::Create(settings.problem, options).value();
    for (const std::string& address : processes_->addresses()) {
      remote_->AddWorker(address, coordinator::WorkerOrigin::kStatic);
    }
    // Let every worker answer its probe before the clock starts.
    for (int tries = 0; tries < 500; ++tries) {
      int ready = 0;
      for (const auto& worker : remote_->WorkerStatuses()) ready += worker.state() == "idle" ? 1 : 0;
      if (ready == workers) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  const std::string& name() const { return name_; }
  int total_threads() const { return workers_ == 0 ? threads_ : workers_ * threads_; }

  Measurement Run() {
    TimedEvaluator evaluator(remote_ ? static_cast<problem::Evaluator&>(*remote_) : *evaluator_);
    const coordinator::RemoteEvaluatorStats before = remote_ ? remote_->stats() : coordinator::RemoteEvaluatorStats{};
    const double worker_cpu = processes_ ? processes_->CpuSeconds() : 0;
    const double cpu = ProcessCpuSeconds();
    const double start = Now();
    absl::StatusOr<coordinator::ExperimentResult> result = coordinator::RunExperiment(settings_, evaluator);
    Measurement m;
    m.wall = Now() - start;
    m.evaluate_wall = evaluator.seconds();
    m.calls = evaluator.calls();
    m.coordinator_cpu = ProcessCpuSeconds() - cpu;
    m.worker_cpu = processes_ ? processes_->CpuSeconds() - worker_cpu : 0;
    if (!result.ok()) {
      std::fprintf(stderr, "%s: %s\n", name_.c_str(), std::string(result.status().message()).c_str());
      std::exit(1);
    }
    m.result = *std::move(result);
    if (remote_) {
      const coordinator::RemoteEvaluatorStats after = remote_->stats();
      m.stats.batches = after.batches - before.batches;
      m.stats.rows = after.rows - before.rows;
      m.stats.failed_batches = after.failed_batches - before.failed_batches;
      m.stats.duplicate_batches = after.duplicate_batches - before.duplicate_batches;
      m.stats.round_trip_seconds = after.round_trip_seconds - before.round_trip_seconds;
      m.stats.worker_seconds = after.worker_seconds - before.worker_seconds;
      m.stats.encode_seconds = after.encode_seconds - before.encode_seconds;
      m.stats.decode_seconds = after.decode_seconds - before.decode_seconds;
    }
    return m;
  }

  bool remote() const { return remote_ != nullptr; }

 private:
  std::string name_;
  coordinator::ExperimentSettings settings_;
  int workers_ = 0;
  int threads_ = 0;
  std::unique_ptr<problem::LocalEvaluator> evaluator_;
  std::unique_ptr<WorkerProcesses> processes_;
  std::unique_ptr<coordinator::RemoteEvaluator> remote_;
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0 : values[values.size() / 2];
}

// Runs every configuration `repetitions` times, interleaved, and prints one
// line per configuration with its median wall time and its ratio to the first.
void Compare(const std::string& title, std::vector<std::unique_ptr<Configuration>>& configurations,
             int repetitions) {
  std::printf("\n%s\n", title.c_str());
  std::vector<std::vector<Measurement>> runs(configurations.size());
  for (int r = 0; r < repetitions; ++r) {
    for (size_t c = 0; c < configurations.size(); ++c) runs[c].push_back(configurations[c]->Run());
  }
  std::vector<double> first_walls;
  for (const Measurement& m : runs[0]) first_walls.push_back(m.wall);
  const double reference = Median(first_walls);
  for (size_t c = 0; c < configurations.size(); ++c) {
    std::vector<double> walls;
    std::string list;
    for (const Measurement& m : runs[c]) {
      walls.push_back(m.wall);
      absl::StrAppend(&list, list.empty() ? "" : " ", absl::SixDigits(m.wall));
    }
    const double wall = Median(walls);
    const Measurement& m = runs[c][0];
    const bool same = SameFront(m.result, runs[0][0].result);
    std::vector<double> evaluate_walls;
    std::vector<double> loop_walls;
    std::vector<double> cpus;
    for (const Measurement& run : runs[c]) {
      evaluate_walls.push_back(run.evaluate_wall);
      loop_walls.push_back(run.wall - run.evaluate_wall);
      cpus.push_back(run.coordinator_cpu + run.worker_cpu);
    }
    // Two steadier views on a shared machine: the median of the ratios of
    // runs made back to back (repetition r of this configuration against
    // repetition r of the first), and the ratio of the fastest runs (load
    // only ever slows a run down).
    std::vector<double> pair_ratios;
    for (size_t r = 0; r < runs[c].size(); ++r) pair_ratios.push_back(runs[c][r].wall / runs[0][r].wall);
    const double fastest = *std::min_element(walls.begin(), walls.end());
    const double fastest_reference = *std::min_element(first_walls.begin(), first_walls.end());
    std::printf("  %-24s wall %7.3f s (runs: %s)  ratio %.3f (of pairs %.3f, of fastest %.3f)  front %s",
                configurations[c]->name().c_str(), wall, list.c_str(), wall / reference, Median(pair_ratios),
                fastest / fastest_reference, same ? "same" : "DIFFERENT");
    // Medians over the runs: the time inside Evaluate and outside it (the
    // loop's own work), and the CPU of every process of the configuration.
    std::printf("\n  %-24s evaluating %.3f s, loop %.3f s; CPU %.3f s (coordinator + workers)", "",
                Median(evaluate_walls), Median(loop_walls), Median(cpus));
    if (c > 0) {
      // Evaluate call k of this configuration against call k of the first in
      // the same repetition (the same rows and seeds: the runs are
      // deterministic): where the difference comes from, per generation or
      // from the test re-evaluation (the last call).
      std::vector<double> generation_extra;
      std::vector<double> test_extra;
      for (size_t r = 0; r < runs[c].size(); ++r) {
        const std::vector<double>& mine = runs[c][r].calls;
        const std::vector<double>& theirs = runs[0][r].calls;
        if (mine.size() != theirs.size() || mine.empty()) continue;
        for (size_t k = 0; k + 1 < mine.size(); ++k) generation_extra.push_back(mine[k] - theirs[k]);
        test_extra.push_back(mine.back() - theirs.back());
      }
      std::printf("\n  %-24s against the first, per training call %+.2f ms (median of %zu), test re-evaluation %+.1f ms",
                  "", 1e3 * Median(generation_extra), generation_extra.size(), 1e3 * Median(test_extra));
    }
    if (configurations[c]->remote()) {
      const double batches = static_cast<double>(std::max<int64_t>(1, m.stats.batches));
      const double rows = static_cast<double>(std::max<int64_t>(1, m.stats.rows));
      std::printf(
          "\n  %-24s %lld batches of %.1f candidates, round trip %.2f ms/batch, of which worker %.2f ms; "
          "request building %.1f us/candidate, answer decoding %.1f us/candidate; worker utilisation %.1f %%; "
          "coordinator CPU %.1f us/evaluation; %lld failed, %lld duplicated",
          "", static_cast<long long>(m.stats.batches), rows / batches, 1e3 * m.stats.round_trip_seconds / batches,
          1e3 * m.stats.worker_seconds / batches, 1e6 * m.stats.encode_seconds / rows,
          1e6 * m.stats.decode_seconds / rows, 100 * m.worker_cpu / (m.wall * configurations[c]->total_threads()),
          1e6 * m.coordinator_cpu / rows, static_cast<long long>(m.stats.failed_batches),
          static_cast<long long>(m.stats.duplicate_batches));
    }
    std::printf("\n");
  }
  std::fflush(stdout);
}

coordinator::ExperimentSettings Settings(int population, int evaluations, int test_seeds) {
  neuroaction::proto::ExperimentConfig config;
  config.set_population(population);
  config.set_evaluations(evaluations);
  config.set_test_seeds(test_seeds);
  return coordinator::ResolveExperimentConfig(config).value();
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  spdlog::set_level(spdlog::level::warn);
  const int threads = absl::GetFlag(FLAGS_threads);
  const int repetitions = absl::GetFlag(FLAGS_repetitions);
  std::string bin = absl::GetFlag(FLAGS_bin);
  if (bin.empty()) bin = std::filesystem::canonical("/proc/self/exe").parent_path().string();
  const std::vector<std::string> sections = absl::StrSplit(absl::GetFlag(FLAGS_sections), ',');
  auto wanted = [&](const std::string& name) {
    return std::find(sections.begin(), sections.end(), name) != sections.end();
  };

  if (wanted("overhead")) {
    const std::vector<std::string> overhead_at = absl::StrSplit(absl::GetFlag(FLAGS_overhead_at), ',');
    for (const auto& [key, population, evaluations, label] :
         {std::tuple{"paper", 50, 1000, "the paper's settings (population 50, 1000 evaluations, 100 test seeds)"},
          std::tuple{"500", 500, 5000, "population 500, 5000 evaluations, 100 test seeds"}}) {
      if (std::find(overhead_at.begin(), overhead_at.end(), key) == overhead_at.end()) continue;
      const coordinator::ExperimentSettings settings = Settings(population, evaluations, 100);
      std::vector<std::unique_ptr<Configuration>> configurations;
      configurations.push_back(
          std::make_unique<Configuration>(absl::StrCat("embedded ", threads, " threads"), settings, bin, 0, threads));
      configurations.push_back(std::make_unique<Configuration>(absl::StrCat("1 worker x ", threads, " threads"),
                                                               settings, bin, 1, threads));
      configurations.push_back(std::make_unique<Configuration>(absl::StrCat(threads, " workers x 1 thread"), settings,
                                                               bin, threads, 1));
      Compare(absl::StrCat("overhead, ", label, ", ", threads, " evaluation threads"), configurations, repetitions);
    }
  }

  if (wanted("scaling")) {
    const coordinator::ExperimentSettings settings = Settings(50, 1000, 100);
    std::vector<std::unique_ptr<Configuration>> configurations;
    configurations.push_back(std::make_unique<Configuration>("1 worker x 1 thread", settings, bin, 1, 1));
    configurations.push_back(std::make_unique<Configuration>("2 workers x 1 thread", settings, bin, 2, 1));
    Compare("scaling, the paper's settings, 1 -> 2 worker processes", configurations, repetitions);
  }

  if (wanted("coordinator")) {
    // One policy step per episode and one vehicle: the workers answer almost
    // at once, so what is measured is the coordinator's own work per
    // evaluation (scheduling, building requests, gRPC, decoding answers),
    // without any MOEA: the same 500-candidate batch evaluated again and again.
    coordinator::ExperimentSettings settings = Settings(500, 500, 1);
    settings.problem.env.duration = 1;
    settings.problem.env.vehicles_count = 1;
    const int light = absl::GetFlag(FLAGS_light_workers);
    std::printf("\ncoordinator cost, %d light workers x 1 thread (one-step episodes), batches of 500 candidates x 2 "
                "seeds\n",
                light);
    WorkerProcesses processes(bin, light, 1);
    std::unique_ptr<coordinator::RemoteEvaluator> remote =
        coordinator::RemoteEvaluator::Create(settings.problem, coordinator::RemoteEvaluatorOptions{}).value();
    for (const std::string& address : processes.addresses()) {
      remote->AddWorker(address, coordinator::WorkerOrigin::kStatic);
    }
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> uniform(-1, 1);
    Eigen::MatrixXd batch(500, static_cast<Eigen::Index>(neuroaction::policy::ParameterCount(settings.problem.architecture)));
    for (Eigen::Index i = 0; i < batch.size(); ++i) batch.data()[i] = uniform(rng);
    const std::vector<uint64_t> seeds = {1, 2};
    if (!remote->Evaluate(batch, seeds, {}).ok()) return 1;  // every worker connected and warm
    const int rounds = 20;
    const coordinator::RemoteEvaluatorStats before = remote->stats();
    const double worker_cpu = processes.CpuSeconds();
    const double cpu = ProcessCpuSeconds();
    const double start = Now();
    for (int r = 0; r < rounds; ++r) {
      if (absl::StatusOr<problem::BatchEvaluation> done = remote->Evaluate(batch, seeds, {}); !done.ok()) {
        std::fprintf(stderr, "%s\n", std::string(done.status().message()).c_str());
        return 1;
      }
    }
    const double wall = Now() - start;
    const double coordinator_cpu = ProcessCpuSeconds() - cpu;
    const double workers_cpu = processes.CpuSeconds() - worker_cpu;
    const coordinator::RemoteEvaluatorStats after = remote->stats();
    const double evaluations = 500.0 * rounds;
    const double batches = static_cast<double>(after.batches - before.batches);
    std::printf("  %.0f evaluations in %.3f s (%.0f evaluations/s), %.0f batches (%.1f candidates each)\n",
                evaluations, wall, evaluations / wall, batches, evaluations / batches);
    std::printf("  coordinator CPU %.1f us/evaluation (%.0f us/batch): request building %.1f us, decoding %.1f us "
                "per evaluation; workers' CPU %.1f us/evaluation\n",
                1e6 * coordinator_cpu / evaluations, 1e6 * coordinator_cpu / batches,
                1e6 * (after.encode_seconds - before.encode_seconds) / evaluations,
                1e6 * (after.decode_seconds - before.decode_seconds) / evaluations, 1e6 * workers_cpu / evaluations);
    neuroaction::v1::EvaluateRequest request;
    neuroaction::wire::AddCandidate(0, batch, 0, seeds, &request);
    neuroaction::v1::EvaluateResponse response;
    *response.add_results() = neuroaction::wire::CandidateResultToProto(0, Eigen::Vector3d(-12.5, -3.25, 0.5), {});
    std::printf("  wire: %zu bytes per candidate sent (%lld weights x 8 + seeds and framing), %zu bytes per result\n",
                request.candidates(0).ByteSizeLong() + 3,
                static_cast<long long>(batch.cols()), response.results(0).ByteSizeLong() + 2);
  }
  return 0;
}
