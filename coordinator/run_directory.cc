#include "coordinator/run_directory.h"

#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "coordinator/experiment_output.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

std::string StorePath(const std::string& directory) {
  return (std::filesystem::path(directory) / kRunStoreFileName).string();
}

}  // namespace

absl::StatusOr<PreparedRun> PrepareNewRun(const std::string& directory, const ExperimentSettings& settings,
                                          const RunStoreOptions& options) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    return absl::PermissionDeniedError(
        absl::StrCat("cannot create the run directory ", directory, ": ", error.message()));
  }
  absl::StatusOr<std::unique_ptr<SqliteRunStore>> store =
      SqliteRunStore::Create(StorePath(directory), settings, options);
  if (!store.ok()) {
    if (absl::IsAlreadyExists(store.status())) {
      return absl::AlreadyExistsError(absl::StrCat(directory, " holds a run already (", kRunStoreFileName,
                                                   "): continue it with --resume ", directory,
                                                   " or choose another --out"));
    }
    return store.status();
  }
  spdlog::info("run store {}", (*store)->path());
  return PreparedRun{directory, settings, *std::move(store), std::nullopt};
}

absl::StatusOr<PreparedRun> PrepareResumedRun(const std::string& directory) {
  absl::StatusOr<std::unique_ptr<SqliteRunStore>> store = SqliteRunStore::Open(StorePath(directory));
  if (!store.ok()) {
    if (absl::IsNotFound(store.status())) {
      return absl::NotFoundError(absl::StrCat(directory, " holds no run to resume (no ", kRunStoreFileName, ")"));
    }
    return store.status();
  }
  absl::StatusOr<std::optional<Checkpoint>> checkpoint = (*store)->LoadCheckpoint();
  if (!checkpoint.ok()) return checkpoint.status();
  if (checkpoint->has_value()) {
    spdlog::info("run store {}: generation {} committed", (*store)->path(), (*checkpoint)->history.size());
  } else {
    spdlog::info("run store {}: no generation committed, starting from the first", (*store)->path());
  }
  ExperimentSettings settings = (*store)->settings();
  return PreparedRun{directory, std::move(settings), *std::move(store), *std::move(checkpoint)};
}

absl::StatusOr<ExperimentResult> RunInDirectory(PreparedRun& run, problem::Evaluator& evaluator,
                                                const std::vector<RunObserver*>& observers) {
  RunStoreObserver store_observer(*run.store);
  RunOptions options;
  options.observers.push_back(&store_observer);
  options.observers.insert(options.observers.end(), observers.begin(), observers.end());
  if (run.checkpoint.has_value()) options.resume_from = &*run.checkpoint;
  absl::StatusOr<ExperimentResult> result = RunExperiment(run.settings, evaluator, options);
  if (!result.ok()) return result.status();
  if (absl::Status s = WriteExperimentOutput(run.settings, *result, run.directory); !s.ok()) return s;
  spdlog::info("wrote {}/summary.json", run.directory);
  return result;
}

}  // namespace neuroaction::coordinator
