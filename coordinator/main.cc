// neuroaction-coordinator: runs a NeuroAction experiment. In the embedded
// one-machine mode (the default) the episodes run on --local-workers threads
// of this process.
//
//   neuroaction-coordinator [--config FILE] --out DIR [--local-workers N]
//                           [--algorithm A] [--seed S] [--evaluations E] [--population P]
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
#include "coordinator/experiment_output.h"
#include "coordinator/experiment_run.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, config, "", "Experiment config (JSON, proto/experiment.proto); default: the paper's settings");
ABSL_FLAG(std::string, out, "", "Output directory (created if missing); required");
ABSL_FLAG(int, local_workers, 0, "Evaluation threads in this process; 0 = one per hardware thread");
ABSL_FLAG(std::optional<std::string>, algorithm, std::nullopt, "Overrides the config's algorithm");
ABSL_FLAG(std::optional<uint64_t>, seed, std::nullopt, "Overrides the config's run seed");
ABSL_FLAG(std::optional<int>, evaluations, std::nullopt, "Overrides the config's evaluation budget");
ABSL_FLAG(std::optional<int>, population, std::nullopt, "Overrides the config's population size");

namespace {

constexpr char kUsage[] =
    "Runs a NeuroAction experiment.\n"
    "  neuroaction-coordinator [--config FILE] --out DIR [--local-workers N]\n"
    "                          [--algorithm A] [--seed S] [--evaluations E] [--population P]";

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "neuroaction-coordinator: %s\n", std::string(status.message()).c_str());
  return neuroaction::cli::ExitCode(status);
}

int Run() {
  namespace coordinator = neuroaction::coordinator;
  const std::string out = absl::GetFlag(FLAGS_out);
  if (out.empty()) return Fail(absl::InvalidArgumentError("--out is required (the output directory)"));

  neuroaction::proto::ExperimentConfig config;
  if (const std::string path = absl::GetFlag(FLAGS_config); !path.empty()) {
    absl::StatusOr<neuroaction::proto::ExperimentConfig> loaded = coordinator::LoadExperimentConfig(path);
    if (!loaded.ok()) return Fail(loaded.status());
    config = *std::move(loaded);
  }
  if (auto v = absl::GetFlag(FLAGS_algorithm)) config.set_algorithm(*v);
  if (auto v = absl::GetFlag(FLAGS_seed)) config.set_seed(*v);
  if (auto v = absl::GetFlag(FLAGS_evaluations)) config.set_evaluations(*v);
  if (auto v = absl::GetFlag(FLAGS_population)) config.set_population(*v);
  absl::StatusOr<coordinator::ExperimentSettings> settings = coordinator::ResolveExperimentConfig(config);
  if (!settings.ok()) return Fail(settings.status());

  int workers = absl::GetFlag(FLAGS_local_workers);
  if (workers < 0 || workers > 1024) {
    return Fail(absl::InvalidArgumentError(absl::StrCat("--local-workers = ", workers, ": expected 0..1024")));
  }
  if (workers == 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  absl::StatusOr<std::unique_ptr<neuroaction::problem::LocalEvaluator>> evaluator =
      neuroaction::problem::LocalEvaluator::Create(settings->problem, workers);
  if (!evaluator.ok()) return Fail(evaluator.status());
  spdlog::info("local evaluation on {} threads, output to {}", workers, out);

  absl::StatusOr<coordinator::ExperimentResult> result = coordinator::RunExperiment(*settings, **evaluator);
  if (!result.ok()) return Fail(result.status());
  if (absl::Status s = coordinator::WriteExperimentOutput(*settings, *result, out); !s.ok()) return Fail(s);
  spdlog::info("wrote {}/summary.json", out);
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
