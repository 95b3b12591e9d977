#include "coordinator/experiment_suite.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/io/file.h"
#include "common/io/json_reader.h"
#include "common/status/status_macros.h"
#include "coordinator/experiment_output.h"
#include "coordinator/experiment_run.h"
#include "coordinator/morl_pg_run.h"
#include "coordinator/run_directory.h"
#include "coordinator/sqlite_run_store.h"

namespace neuroaction::coordinator {
namespace {

// A summary.json's text parsed, or nullopt when the run is not complete.
absl::StatusOr<std::optional<nlohmann::json>> CompletedSummary(const std::filesystem::path& run_directory) {
  const std::filesystem::path path = run_directory / "summary.json";
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::optional<nlohmann::json>();
  ASSIGN_OR_RETURN(nlohmann::json summary, io::ReadJsonFile(path.string()));
  if (!summary.is_object()) {
    return absl::FailedPreconditionError(absl::StrCat(path.string(), " is not a JSON object; delete the run directory to redo it"));
  }
  return std::optional<nlohmann::json>(std::move(summary));
}

// The part of a summary that identifies what was run.
absl::Status CheckSameRun(const nlohmann::json& summary, const ExperimentSettings& settings,
                          const nlohmann::json* baseline_settings, const std::filesystem::path& run_directory) {
  ASSIGN_OR_RETURN(const nlohmann::json config, ResolvedConfigJson(settings));
  bool same = summary.contains("config") && summary["config"] == config;
  if (same && baseline_settings != nullptr) {
    same = summary.contains("baseline") && summary["baseline"].is_object();
    for (const auto& [key, value] : baseline_settings->items()) {
      same = same && summary["baseline"].contains(key) && summary["baseline"][key] == value;
    }
  }
  if (same) return absl::OkStatus();
  return absl::FailedPreconditionError(
      absl::StrCat(run_directory.string(), " holds a complete run with other settings than this suite's; use another ",
                   "output directory or delete that run"));
}

SuiteProgress Completed(const nlohmann::json& summary) {
  SuiteProgress progress;
  if (summary.contains("hv_train") && summary["hv_train"].is_number()) progress.hv_train = summary["hv_train"];
  if (summary.contains("hv_test") && summary["hv_test"].is_number()) progress.hv_test = summary["hv_test"];
  if (summary.contains("front_train") && summary["front_train"].is_array()) {
    progress.front_size = static_cast<int>(summary["front_train"].size());
  }
  return progress;
}

absl::Status CheckSuiteFile(const Suite& suite, const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / "suite.json";
  ASSIGN_OR_RETURN(const nlohmann::ordered_json resolved, ResolvedSuiteJson(suite));
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    ASSIGN_OR_RETURN(const nlohmann::json existing, io::ReadJsonFile(path.string()));
    if (existing != nlohmann::json(resolved)) {
      return absl::FailedPreconditionError(absl::StrCat(path.string(), " describes another suite than '",
                                                        suite.name, "'; use another output directory"));
    }
  }
  return io::WriteFile(path.string(), resolved.dump(2) + "\n");
}

// The directory of one of the suite's MOEA runs, an ordinary run directory:
// the run continued from its last committed generation when an earlier
// suite was cut short in it (a run store, no summary.json), else a new run.
// What else is in it was left by an unfinished run of this suite and is
// overwritten.
absl::StatusOr<PreparedRun> PrepareSuiteRun(const std::filesystem::path& directory,
                                            const ExperimentSettings& settings) {
  std::error_code error;
  if (!std::filesystem::exists(directory / kRunStoreFileName, error)) {
    return PrepareNewRun(directory.string(), settings, {.overwrite = true, .store = {}});
  }
  ASSIGN_OR_RETURN(PreparedRun resumed, PrepareResumedRun(directory.string()));
  ASSIGN_OR_RETURN(const nlohmann::json recorded, ResolvedConfigJson(resumed.settings));
  ASSIGN_OR_RETURN(const nlohmann::json wanted, ResolvedConfigJson(settings));
  if (recorded != wanted) {
    return absl::FailedPreconditionError(absl::StrCat(
        directory.string(), " holds an unfinished run with other settings than this suite's; use another ",
        "output directory or delete that run"));
  }
  return resumed;
}


}  // namespace

std::string SuiteRunDirectory(const SuiteAlgorithm& algorithm, int run) {
  return absl::StrCat("runs/", algorithm.name, "/seed-", run);
}

std::string SuiteBaselineDirectory(int run) { return absl::StrCat("baseline/", baseline::kMorlPgName, "/seed-", run); }

absl::Status RunSuite(const Suite& suite, const std::string& directory, const SuiteOptions& options) {
  if (!options.make_evaluator) return absl::InvalidArgumentError("RunSuite: no evaluator factory");
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path root(directory);
  std::error_code error;
  std::filesystem::create_directories(root, error);
  if (error) return absl::InternalError(absl::StrCat("cannot create ", root.string(), ": ", error.message()));
  RETURN_IF_ERROR(CheckSuiteFile(suite, root));

  const int per_round = static_cast<int>(suite.algorithms.size()) + (suite.baseline ? 1 : 0);
  const int total = suite.runs * per_round;
  int finished = 0;
  int executed = 0;
  double executed_seconds = 0.0;
  auto report = [&](SuiteProgress progress, const std::string& run) {
    progress.finished = ++finished;
    progress.total = total;
    progress.run = run;
    progress.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!progress.skipped) {
      ++executed;
      executed_seconds += progress.run_seconds;
    }
    progress.eta_seconds = executed > 0 ? (total - finished) * executed_seconds / executed : 0.0;
    if (options.on_progress) options.on_progress(progress);
  };

  // One run: skipped when complete with the same settings, else executed
  // (and its files written) by `execute`.
  using Execute = std::function<absl::StatusOr<ExperimentResult>(const std::filesystem::path&)>;
  auto run_one = [&](const std::string& run, const ExperimentSettings& settings,
                     const nlohmann::json* baseline_settings, const Execute& execute) -> absl::Status {
    ASSIGN_OR_RETURN(const std::optional<nlohmann::json> summary, CompletedSummary(root / run));
    if (summary.has_value()) {
      RETURN_IF_ERROR(CheckSameRun(*summary, settings, baseline_settings, root / run));
      SuiteProgress progress = Completed(*summary);
      progress.skipped = true;
      report(progress, run);
      return absl::OkStatus();
    }
    absl::StatusOr<ExperimentResult> result = execute(root / run);
    if (!result.ok()) return absl::Status(result.status().code(), absl::StrCat(run, ": ", result.status().message()));
    SuiteProgress progress;
    progress.hv_train = result->hv_train;
    progress.hv_test = result->hv_test;
    progress.front_size = static_cast<int>(result->front.size());
    progress.run_seconds = result->wall_seconds;
    report(progress, run);
    return absl::OkStatus();
  };

  for (int k = 0; k < suite.runs; ++k) {
    for (const SuiteAlgorithm& algorithm : suite.algorithms) {
      const ExperimentSettings settings = ForRun(algorithm.settings, suite, k);
      absl::Status status = run_one(
          SuiteRunDirectory(algorithm, k), settings, nullptr,
          [&](const std::filesystem::path& directory) -> absl::StatusOr<ExperimentResult> {
            ASSIGN_OR_RETURN(PreparedRun run, PrepareSuiteRun(directory, settings));
            ASSIGN_OR_RETURN(const std::unique_ptr<problem::Evaluator> evaluator,
                             options.make_evaluator(settings.problem));
            return RunInDirectory(run, *evaluator);
          });
      if (!status.ok()) return status;
    }
    if (!suite.baseline) continue;
    const SuiteBaseline& baseline = *suite.baseline;
    const ExperimentSettings settings = ForRun(baseline.settings, suite, k);
    const nlohmann::json baseline_settings(MorlPgSettingsJson(baseline.morl_pg, baseline.network));
    // The baseline trains in one go (no generations to checkpoint): a run cut
    // short starts over.
    absl::Status status = run_one(
        SuiteBaselineDirectory(k), settings, &baseline_settings,
        [&](const std::filesystem::path& directory) -> absl::StatusOr<ExperimentResult> {
          ASSIGN_OR_RETURN(const std::unique_ptr<problem::Evaluator> evaluator,
                           options.make_evaluator(settings.problem));
          ASSIGN_OR_RETURN(MorlPgRun run, RunMorlPg(settings, baseline.morl_pg, *evaluator, options.training_threads));
          RETURN_IF_ERROR(WriteExperimentOutput(settings, run.result, directory.string(),
                                                MorlPgSummary(baseline.morl_pg, baseline.network, run)));
          return std::move(run.result);
        });
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace neuroaction::coordinator
