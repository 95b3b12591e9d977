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
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "common/service/security_flags.h"
#include "coordinator/coordinator_server.h"
#include "coordinator/experiment_config.h"
#include "coordinator/evaluation_flags.h"
#include "coordinator/experiment_run.h"
#include "coordinator/interruptible_evaluator.h"
#include "coordinator/remote_evaluator.h"
#include "coordinator/run_evaluator.h"
#include "coordinator/run_directory.h"
#include "coordinator/run_status.h"
#include "coordinator/signal_watcher.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, config, "", "Experiment config (JSON, proto/experiment.proto); default: the paper's settings");
ABSL_FLAG(std::string, out, "", "Output directory (created if missing); required");
ABSL_FLAG(std::string, listen, "",
          "HOST:PORT to serve worker registration, heartbeats, status (neuroaction-status), health and reflection");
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
absl::StatusOr<coordinator::PreparedRun> PrepareRun(const coordinator::EvaluationChoice& evaluation) {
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
  const int threads = evaluation.distributed ? 1 : evaluation.local_threads;
  if (absl::Status s = coordinator::CheckRunMemory(*settings, threads,
                                                   absl::GetFlag(FLAGS_population) ? "--population" : "population");
      !s.ok()) {
    return s;
  }
  return coordinator::PrepareNewRun(
      out, *settings,
      {.overwrite = absl::GetFlag(FLAGS_overwrite), .store = {.record_episodes = absl::GetFlag(FLAGS_record_episodes)}});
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
  absl::StatusOr<coordinator::EvaluationChoice> choice =
      coordinator::EvaluationChoiceFromFlags(*security, /*listen=*/!listen.empty());
  if (!choice.ok()) return Fail(choice.status());
  // Before any evaluation: a run directory that cannot be made, written or
  // locked, or that holds another run, stops the run here.
  absl::StatusOr<coordinator::PreparedRun> run = PrepareRun(*choice);
  if (!run.ok()) return Fail(run.status());
  const coordinator::ExperimentSettings& settings = run->settings;
  absl::StatusOr<std::unique_ptr<coordinator::RunEvaluator>> chosen =
      coordinator::RunEvaluator::Create(*choice, settings.problem);
  if (!chosen.ok()) return Fail(chosen.status());
  coordinator::RemoteEvaluator* remote = (*chosen)->remote();
  coordinator::InterruptibleEvaluator evaluator(**chosen);
  spdlog::info("{}, run directory {}", (*chosen)->description(), run->directory);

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
