// neuroaction-coordinator: runs a NeuroAction experiment. In the embedded
// one-machine mode (the default) the episodes run on --local-workers threads
// of this process. Every generation is committed to DIR/run.sqlite; --resume
// DIR continues a run that was stopped or killed.
//
//   neuroaction-coordinator [--config FILE] --out DIR [--local-workers N]
//                           [--algorithm A] [--seed S] [--evaluations E] [--population P]
//                           [--record-episodes] [--overwrite]
//   neuroaction-coordinator --resume DIR [--local-workers N]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "common/problem/local/local_evaluator.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/run_directory.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, config, "", "Experiment config (JSON, proto/experiment.proto); default: the paper's settings");
ABSL_FLAG(std::string, out, "", "Output directory (created if missing); required");
ABSL_FLAG(int, local_workers, 0, "Evaluation threads in this process; 0 = one per hardware thread");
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
    "  neuroaction-coordinator [--config FILE] --out DIR [--local-workers N]\n"
    "                          [--algorithm A] [--seed S] [--evaluations E] [--population P]\n"
    "                          [--record-episodes] [--overwrite]\n"
    "  neuroaction-coordinator --resume DIR [--local-workers N]";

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
  if (auto v = absl::GetFlag(FLAGS_algorithm)) config.set_algorithm(*v);
  if (auto v = absl::GetFlag(FLAGS_seed)) config.set_seed(*v);
  if (auto v = absl::GetFlag(FLAGS_evaluations)) config.set_evaluations(*v);
  if (auto v = absl::GetFlag(FLAGS_population)) config.set_population(*v);
  return coordinator::ResolveExperimentConfig(config);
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
  return coordinator::PrepareNewRun(
      out, *settings,
      {.overwrite = absl::GetFlag(FLAGS_overwrite), .store = {.record_episodes = absl::GetFlag(FLAGS_record_episodes)}});
}

int Run() {
  int workers = absl::GetFlag(FLAGS_local_workers);
  if (workers < 0 || workers > 1024) {
    return Fail(absl::InvalidArgumentError(absl::StrCat("--local-workers = ", workers, ": expected 0..1024")));
  }
  if (workers == 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Before any evaluation: a run directory that cannot be made, written or
  // locked, or that holds another run, stops the run here.
  absl::StatusOr<coordinator::PreparedRun> run = PrepareRun();
  if (!run.ok()) return Fail(run.status());
  const coordinator::ExperimentSettings& settings = run->settings;
  absl::StatusOr<std::unique_ptr<neuroaction::problem::LocalEvaluator>> evaluator =
      neuroaction::problem::LocalEvaluator::Create(settings.problem, workers);
  if (!evaluator.ok()) return Fail(evaluator.status());
  spdlog::info("local evaluation on {} threads, output to {}", workers, run->directory);

  absl::StatusOr<coordinator::ExperimentResult> result = coordinator::RunInDirectory(*run, **evaluator);
  if (!result.ok()) return Fail(result.status());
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
  return Run();
}
