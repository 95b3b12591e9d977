#include "coordinator/run_directory.h"

#include <array>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/io/file.h"
#include "coordinator/experiment_output.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

namespace fs = std::filesystem;

// Every file a run writes into its directory (experiment_output.h and the
// store with SQLite's companions), summary.json first: removed first when a
// run starts over, so that it never stands beside files of another run.
constexpr std::array<const char*, 8> kRunFiles = {
    "summary.json", "run.sqlite", "run.sqlite-wal", "run.sqlite-shm",
    "generations.csv", "front.csv", "layout.json", "policies"};

std::string StorePath(const std::string& directory) { return (fs::path(directory) / kRunStoreFileName).string(); }

// `directory` created if missing and locked.
absl::StatusOr<RunDirectoryLock> CreateAndLock(const std::string& directory) {
  std::error_code error;
  const fs::file_status status = fs::status(directory, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    return absl::InvalidArgumentError(absl::StrCat("the run directory ", directory, " is not a directory"));
  }
  fs::create_directories(directory, error);
  if (error) {
    return absl::PermissionDeniedError(
        absl::StrCat("cannot create the run directory ", directory, ": ", error.message()));
  }
  return RunDirectoryLock::Acquire(directory);
}

// The run files present in `directory`.
absl::StatusOr<std::vector<std::string>> RunFilesIn(const std::string& directory) {
  std::vector<std::string> present;
  for (const char* name : kRunFiles) {
    std::error_code error;
    const bool exists = fs::exists(fs::symlink_status(fs::path(directory) / name, error));
    if (error && error != std::errc::no_such_file_or_directory) {
      return absl::PermissionDeniedError(
          absl::StrCat("cannot look for ", name, " in the run directory ", directory, ": ", error.message()));
    }
    if (exists) present.push_back(name);
  }
  return present;
}

absl::Status RemoveRunFiles(const std::string& directory, const std::vector<std::string>& files) {
  for (const std::string& name : files) {  // in kRunFiles order: summary.json first
    std::error_code error;
    fs::remove_all(fs::path(directory) / name, error);
    if (error) {
      return absl::PermissionDeniedError(absl::StrCat("--overwrite: cannot remove ", name, " from ", directory,
                                                      ": ", error.message()));
    }
  }
  return absl::OkStatus();
}

// Removes the temporaries of writes a killed process left in `directory`
// and its policies/ (io::IsWriteFileTemporary); the directory is locked, so
// no live writer owns them. Failing to remove one only leaves it behind.
void RemoveStaleTemporaries(const std::string& directory) {
  int removed = 0;
  for (const fs::path& folder : {fs::path(directory), fs::path(directory) / "policies"}) {
    std::error_code error;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (!io::IsWriteFileTemporary(it->path().filename().string())) continue;
      std::error_code ignored;
      if (fs::remove(it->path(), ignored)) ++removed;
    }
  }
  if (removed > 0) spdlog::info("removed {} temporary files of interrupted writes from {}", removed, directory);
}

}  // namespace

absl::StatusOr<PreparedRun> PrepareNewRun(const std::string& directory, const ExperimentSettings& settings,
                                          const NewRunOptions& options) {
  absl::StatusOr<RunDirectoryLock> lock = CreateAndLock(directory);
  if (!lock.ok()) return lock.status();
  RemoveStaleTemporaries(directory);
  absl::StatusOr<std::vector<std::string>> present = RunFilesIn(directory);
  if (!present.ok()) return present.status();
  if (!present->empty()) {
    if (!options.overwrite) {
      return absl::AlreadyExistsError(absl::StrCat(
          directory, " holds a run already (", absl::StrJoin(*present, ", "), "): continue it with --resume ",
          directory, ", start it afresh with --overwrite, or choose another --out"));
    }
    if (absl::Status s = RemoveRunFiles(directory, *present); !s.ok()) return s;
    spdlog::info("--overwrite: removed {} from {}", absl::StrJoin(*present, ", "), directory);
  }
  return PreparedRun{directory, *std::move(lock), settings, options.store, nullptr, std::nullopt};
}

absl::StatusOr<PreparedRun> PrepareResumedRun(const std::string& directory) {
  std::error_code error;
  if (!fs::exists(StorePath(directory), error)) {
    return absl::NotFoundError(absl::StrCat(directory, " holds no run to resume (no ", kRunStoreFileName, ")"));
  }
  absl::StatusOr<RunDirectoryLock> lock = RunDirectoryLock::Acquire(directory);
  if (!lock.ok()) return lock.status();
  RemoveStaleTemporaries(directory);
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
  const RunStoreOptions store_options{.record_episodes = (*store)->records_episodes()};
  return PreparedRun{directory,     *std::move(lock),     std::move(settings),
                     store_options, *std::move(store),    *std::move(checkpoint)};
}

absl::StatusOr<ExperimentResult> RunInDirectory(PreparedRun& run, problem::Evaluator& evaluator,
                                                const std::vector<RunObserver*>& observers) {
  if (run.store == nullptr) {
    absl::StatusOr<std::unique_ptr<SqliteRunStore>> created =
        SqliteRunStore::Create(StorePath(run.directory), run.settings, run.store_options);
    if (!created.ok()) return created.status();
    spdlog::info("run store {}", (*created)->path());
    run.store = *std::move(created);
  }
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
