// neuroaction-coordinator: runs a NeuroAction experiment. In the embedded
// one-machine mode (the default) the episodes run on --local-workers threads
// of this process; with --workers they run on neuroaction-worker processes
// (coordinator/remote_evaluator.h). --listen serves registration, heartbeat,
// status, health and reflection. Every generation is committed to
// DIR/run.sqlite; --resume DIR continues a run that was stopped or killed.
// SIGTERM/SIGINT end the run after the generation in progress (a second
// signal, or no worker to finish it: at once) and exit 1.
//
//   neuroaction-coordinator [--config FILE] --out DIR [--local-workers N | --workers ADDR,...]
//                           [--listen HOST:PORT] [--worker-timeout S] [--batch-timeout S]
//                           [--algorithm A] [--seed S] [--evaluations E] [--population P]
//                           [--record-episodes] [--overwrite]
//   neuroaction-coordinator --resume DIR [--local-workers N | --workers ADDR,...] [--listen HOST:PORT]
// with, for either: [--tls-cert FILE --tls-key FILE] [--tls-ca FILE] [--token-file FILE] [--insecure]
#include <string.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "common/problem/local/local_evaluator.h"
#include "common/service/security_flags.h"
#include "coordinator/coordinator_server.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/interruptible_evaluator.h"
#include "coordinator/remote_evaluator.h"
#include "coordinator/run_directory.h"
#include "coordinator/run_status.h"
#include "coordinator/signal_watcher.h"
#include "coordinator/worker_discovery.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, config, "", "Experiment config (JSON, proto/experiment.proto); default: the paper's settings");
ABSL_FLAG(std::string, out, "", "Output directory (created if missing); required");
ABSL_FLAG(int, local_workers, 0, "Evaluation threads in this process; 0 = one per hardware thread");
ABSL_FLAG(std::string, workers, "",
          "Evaluate on neuroaction-worker processes instead: HOST:PORT,HOST:PORT,... and/or dns:///NAME:PORT (every "
          "address of NAME, re-resolved every --dns-refresh s), or 'registered' (only workers started with "
          "--coordinator, which needs --listen)");
ABSL_FLAG(std::string, listen, "",
          "HOST:PORT to serve worker registration, heartbeats, status (neuroaction-status), health and reflection");
ABSL_FLAG(double, worker_timeout, 60,
          "Seconds the run waits while no worker is ready before it fails (the checkpoint stays for --resume)");
ABSL_FLAG(double, batch_timeout, 30,
          "Deadline in seconds of one batch sent to a worker; a worker that misses it is marked failed and its "
          "batch goes to others");
ABSL_FLAG(double, dns_refresh, 5, "Seconds between two resolutions of a dns:/// worker name");
ABSL_FLAG(std::optional<std::string>, algorithm, std::nullopt, "Overrides the config's algorithm");
ABSL_FLAG(std::optional<uint64_t>, seed, std::nullopt, "Overrides the config's run seed");
ABSL_FLAG(std::optional<int>, evaluations, std::nullopt, "Overrides the config's evaluation budget");
ABSL_FLAG(std::optional<int>, population, std::nullopt, "Overrides the config's population size");
ABSL_FLAG(std::string, resume, "",
          "Continues the run in this directory from its last committed generation (DIR/run.sqlite holds its "
          "config; give no --config, --out or overrides)");
ABSL_FLAG(bool, overwrite, false,
          "Start afresh in an --out directory that holds a run (its run files are removed; without it such a "
          "directory is refused)");
ABSL_FLAG(bool, record_episodes, false, "Also record every evaluation's per-episode outcomes in DIR/run.sqlite");

namespace {

namespace coordinator = neuroaction::coordinator;

constexpr char kUsage[] =
    "Runs a NeuroAction experiment.\n"
    "  neuroaction-coordinator [--config FILE] --out DIR [--local-workers N | --workers ADDR,ADDR,... |\n"
    "                          --workers dns:///NAME:PORT | --workers registered] [--listen HOST:PORT]\n"
    "                          [--worker-timeout S] [--batch-timeout S] [--dns-refresh S]\n"
    "                          [--algorithm A] [--seed S] [--evaluations E] [--population P]\n"
    "                          [--record-episodes] [--overwrite]\n"
    "  neuroaction-coordinator --resume DIR [--local-workers N | --workers ...] [--listen HOST:PORT]\n"
    "with, for either: [--tls-cert FILE --tls-key FILE] [--tls-ca FILE] [--token-file FILE] [--insecure]\n"
    "Serving plaintext on a non-loopback --listen address needs --insecure (README.md, Securing a cluster).";

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "neuroaction-coordinator: %s\n", std::string(status.message()).c_str());
  return neuroaction::cli::ExitCode(status);
}

// The experiment of --config and the overrides.
absl::StatusOr<coordinator::ExperimentSettings> NewExperiment() {
  neuroaction::proto::ExperimentConfig config;
  if (const std::string path = absl::GetFlag(FLAGS_config); !path.empty()) {
    absl::StatusOr<neuroaction::proto::ExperimentConfig> loaded = coordinator::LoadExperimentConfig(path);
    if (!loaded.ok()) return loaded.status();
    config = *std::move(loaded);
  }
  // An error about an overridden value names the flag.
  return coordinator::ResolveExperimentConfig(
      config, coordinator::ExperimentOverrides{absl::GetFlag(FLAGS_algorithm), absl::GetFlag(FLAGS_seed),
                                               absl::GetFlag(FLAGS_evaluations), absl::GetFlag(FLAGS_population)});
}

// The run directory: a new run of --config and the overrides in --out, or
// the run in --resume as its store recorded it; locked and writable.
absl::StatusOr<coordinator::PreparedRun> PrepareRun() {
  const std::string resume = absl::GetFlag(FLAGS_resume);
  const std::string out = absl::GetFlag(FLAGS_out);
  if (!resume.empty()) {
    if (!out.empty() || !absl::GetFlag(FLAGS_config).empty() || absl::GetFlag(FLAGS_algorithm) ||
        absl::GetFlag(FLAGS_seed) || absl::GetFlag(FLAGS_evaluations) || absl::GetFlag(FLAGS_population) ||
        absl::GetFlag(FLAGS_record_episodes) || absl::GetFlag(FLAGS_overwrite)) {
      return absl::InvalidArgumentError(
          "--resume DIR continues the experiment recorded in DIR/run.sqlite; it takes no --out, --config, "
          "--algorithm, --seed, --evaluations, --population, --record-episodes or --overwrite");
    }
    return coordinator::PrepareResumedRun(resume);
  }
  if (out.empty()) return absl::InvalidArgumentError("--out is required (the output directory), or --resume DIR");
  absl::StatusOr<coordinator::ExperimentSettings> settings = NewExperiment();
  if (!settings.ok()) return settings.status();
  // Before the directory is made: a run that cannot fit is refused with its figure.
  const int local_workers = absl::GetFlag(FLAGS_local_workers);
  const int threads = !absl::GetFlag(FLAGS_workers).empty()         ? 1
                      : local_workers > 0 && local_workers <= 1024 ? local_workers
                                                                   : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (absl::Status s = coordinator::CheckRunMemory(*settings, threads,
                                                   absl::GetFlag(FLAGS_population) ? "--population" : "population");
      !s.ok()) {
    return s;
  }
  return coordinator::PrepareNewRun(
      out, *settings,
      {.overwrite = absl::GetFlag(FLAGS_overwrite), .store = {.record_episodes = absl::GetFlag(FLAGS_record_episodes)}});
}

// The run's evaluator: threads of this process (embedded), or worker
// processes found through --workers and registration.
struct Evaluation {
  std::unique_ptr<neuroaction::problem::LocalEvaluator> local;
  std::unique_ptr<coordinator::RemoteEvaluator> remote;
  std::unique_ptr<coordinator::WorkerDiscovery> discovery;  // feeds *remote; destroyed first
  std::string description;                                   // for the log
  neuroaction::problem::Evaluator& evaluator() const {
    return remote ? static_cast<neuroaction::problem::Evaluator&>(*remote) : *local;
  }
};

absl::StatusOr<Evaluation> MakeEvaluation(const neuroaction::problem::ProblemSpec& problem,
                                          const neuroaction::service::TransportSecurity& security) {
  Evaluation evaluation;
  const std::string workers_flag = absl::GetFlag(FLAGS_workers);
  if (workers_flag.empty()) {
    int threads = absl::GetFlag(FLAGS_local_workers);
    if (threads < 0 || threads > 1024) {
      return absl::InvalidArgumentError(absl::StrCat("--local-workers = ", threads, ": expected 0..1024"));
    }
    if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    absl::StatusOr<std::unique_ptr<neuroaction::problem::LocalEvaluator>> local =
        neuroaction::problem::LocalEvaluator::Create(problem, threads);
    if (!local.ok()) return local.status();
    evaluation.local = *std::move(local);
    evaluation.description = absl::StrCat("local evaluation on ", threads, " threads");
    return evaluation;
  }
  if (absl::GetFlag(FLAGS_local_workers) != 0) {
    return absl::InvalidArgumentError(
        "--local-workers and --workers exclude each other: evaluation runs either in this process or on workers");
  }
  coordinator::WorkerSources sources;
  if (workers_flag == "registered") {
    if (absl::GetFlag(FLAGS_listen).empty()) {
      return absl::InvalidArgumentError("--workers registered needs --listen HOST:PORT (where workers register)");
    }
  } else {
    absl::StatusOr<coordinator::WorkerSources> parsed = coordinator::ParseWorkerSources(workers_flag);
    if (!parsed.ok()) return parsed.status();
    sources = *std::move(parsed);
  }
  const double dns_refresh = absl::GetFlag(FLAGS_dns_refresh);
  if (!(dns_refresh > 0)) {
    return absl::InvalidArgumentError(absl::StrCat("--dns-refresh = ", dns_refresh, ": expected seconds > 0"));
  }
  coordinator::RemoteEvaluatorOptions options;
  options.worker_timeout_seconds = absl::GetFlag(FLAGS_worker_timeout);
  options.batch_timeout_seconds = absl::GetFlag(FLAGS_batch_timeout);
  options.security = security;
  absl::StatusOr<std::unique_ptr<coordinator::RemoteEvaluator>> remote =
      coordinator::RemoteEvaluator::Create(problem, options);
  if (!remote.ok()) return remote.status();
  evaluation.remote = *std::move(remote);
  evaluation.discovery = std::make_unique<coordinator::WorkerDiscovery>(sources, *evaluation.remote, dns_refresh);
  evaluation.description = absl::StrCat("evaluation on workers (", workers_flag, ")");
  return evaluation;
}

int Run(const sigset_t& stop_signals) {
  // Before the run directory is touched: unusable certificates or token, or
  // a plaintext --listen that needs --insecure.
  absl::StatusOr<neuroaction::service::TransportSecurity> security = neuroaction::service::LoadTransportSecurityFlags();
  if (!security.ok()) return Fail(security.status());
  const std::string listen = absl::GetFlag(FLAGS_listen);
  absl::StatusOr<neuroaction::service::ServerSecurity> server_security = neuroaction::service::ServerSecurity();
  if (!listen.empty()) server_security = security->ForServer(listen);
  if (!server_security.ok()) return Fail(server_security.status());
  // Before any evaluation: a run directory that cannot be made, written or
  // locked, or that holds another run, stops the run here.
  absl::StatusOr<coordinator::PreparedRun> run = PrepareRun();
  if (!run.ok()) return Fail(run.status());
  const coordinator::ExperimentSettings& settings = run->settings;
  absl::StatusOr<Evaluation> evaluation = MakeEvaluation(settings.problem, *security);
  if (!evaluation.ok()) return Fail(evaluation.status());
  coordinator::RemoteEvaluator* remote = evaluation->remote.get();
  coordinator::InterruptibleEvaluator evaluator(evaluation->evaluator());
  spdlog::info("{}, run directory {}", evaluation->description, run->directory);

  // The store commits each generation before the board sees it.
  const std::string run_id = std::filesystem::path(run->directory).lexically_normal().filename().string();
  coordinator::RunStatusBoard board(run_id.empty() ? run->directory : run_id, settings.algorithm,
                                    settings.evaluations, /*checkpointed=*/true);
  std::unique_ptr<coordinator::CoordinatorServer> server;
  if (!listen.empty()) {
    absl::StatusOr<std::unique_ptr<coordinator::CoordinatorServer>> started =
        coordinator::CoordinatorServer::Start(listen, *server_security, board.Snapshot(false).run_id(), board, remote);
    if (!started.ok()) return Fail(started.status());
    server = *std::move(started);
    spdlog::info("serving registration, status and health on {} ({})", server->address(),
                 server_security->description);
  }

  std::atomic<bool> interrupted{false};
  coordinator::SignalWatcher watcher(stop_signals, [&](int signal, int count) {
    interrupted = true;
    const std::string reason = absl::StrCat("interrupted by SIG", sigabbrev_np(signal));
    evaluator.Interrupt(reason);
    if (count > 1 && remote == nullptr) {
      // Threads of this process cannot drop a batch half done; every
      // finished generation is committed already.
      spdlog::warn("{} again: stopping at once", reason);
      std::_Exit(1);
    }
    if (remote != nullptr && (count > 1 || remote->waiting_for_workers())) {
      spdlog::warn("{}: stopping now, work in flight is abandoned", reason);
      remote->Stop(reason);
    } else {
      spdlog::warn("{}: finishing the generation in progress, then stopping (again to stop at once)", reason);
    }
  });

  absl::StatusOr<coordinator::ExperimentResult> result = coordinator::RunInDirectory(*run, evaluator, {&board});
  if (!result.ok()) {
    std::string message(result.status().message());
    if (result.status().code() == absl::StatusCode::kUnavailable) {
      absl::StrAppend(&message, "; start workers (or fix --workers) and resume with --resume ", run->directory);
    } else if (interrupted) {
      absl::StrAppend(&message, "; resume with --resume ", run->directory);
    }
    // A run cut short is a failure while running (exit 1), whatever its code.
    return Fail(absl::Status(interrupted ? absl::StatusCode::kCancelled : result.status().code(), message));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(argc, argv, kUsage);
  if (command_line.exit_code) return *command_line.exit_code;
  if (command_line.positional.size() > 1) {
    std::fprintf(stderr, "neuroaction-coordinator: unexpected argument '%s' (see --help)\n",
                 command_line.positional[1].c_str());
    return 2;
  }
  // Progress goes to stderr so that stdout stays free for scripts.
  spdlog::set_default_logger(spdlog::stderr_color_mt("coordinator"));
  spdlog::set_pattern("[%H:%M:%S.%e] %v");
  // Blocked before any thread starts, so that only the SignalWatcher sees them.
  const sigset_t stop_signals = coordinator::BlockStopSignals();
  return Run(stop_signals);
}
