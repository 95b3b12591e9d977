// A run directory from start to end: locked by one coordinator
// (DIR/run.lock) and checked writable before anything is evaluated,
// DIR/run.sqlite (the run store) from the moment the run starts, a
// checkpoint committed after every generation, the output files
// (experiment_output.h) when the run ends. A run killed at any point
// continues with PrepareResumedRun on the same directory and ends with the
// files an uninterrupted run writes (timings aside).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "coordinator/checkpoint.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/run_directory_lock.h"
#include "coordinator/run_observer.h"
#include "coordinator/run_store.h"
#include "coordinator/sqlite_run_store.h"

namespace neuroaction::coordinator {

struct PreparedRun {
  std::string directory;
  RunDirectoryLock lock;  // held until the run is destroyed, after its store
  ExperimentSettings settings;
  RunStoreOptions store_options;
  // Null for a new run until RunInDirectory creates it (so that a run whose
  // evaluator cannot be made leaves no run behind).
  std::unique_ptr<RunStore> store;
  // Where to continue; nullopt for a run that has committed no generation.
  std::optional<Checkpoint> checkpoint;
};

struct NewRunOptions {
  // Start afresh in a directory that holds a run: its files are removed
  // (summary.json first), other files are left alone.
  bool overwrite = false;
  RunStoreOptions store;
};

// A new run in `directory`, created if missing, locked and checked
// writable. AlreadyExists when it holds a run (any of the files a run
// writes) unless options.overwrite; InvalidArgument when it is not a
// directory; PermissionDenied when it cannot be created or written;
// FailedPrecondition, naming the holder, when another coordinator has it.
absl::StatusOr<PreparedRun> PrepareNewRun(const std::string& directory, const ExperimentSettings& settings,
                                          const NewRunOptions& options);

// The run in `directory` as its store last committed it, with the
// experiment the store recorded, locked like a new run. NotFound when there
// is no run store.
absl::StatusOr<PreparedRun> PrepareResumedRun(const std::string& directory);

// RunExperiment with the store attached first (so later observers see a
// generation only once it is committed) and `observers` after it, then the
// output files in run.directory. `evaluator` must evaluate run.settings.problem.
absl::StatusOr<ExperimentResult> RunInDirectory(PreparedRun& run, problem::Evaluator& evaluator,
                                                const std::vector<RunObserver*>& observers = {});

}  // namespace neuroaction::coordinator
