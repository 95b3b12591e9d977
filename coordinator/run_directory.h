// A run directory from start to end: DIR/run.sqlite (the run store) from
// the moment the run is created, a checkpoint committed after every
// generation, the output files (experiment_output.h) when the run ends. A
// run killed at any point continues with PrepareResumedRun on the same
// directory and ends with the files an uninterrupted run writes (timings
// aside).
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
#include "coordinator/run_observer.h"
#include "coordinator/run_store.h"
#include "coordinator/sqlite_run_store.h"

namespace neuroaction::coordinator {

struct PreparedRun {
  std::string directory;
  ExperimentSettings settings;
  std::unique_ptr<RunStore> store;
  // Where to continue; nullopt for a run that has committed no generation.
  std::optional<Checkpoint> checkpoint;
};

// A new run in `directory` (created if missing). AlreadyExists when it
// holds a run store already (resume it instead).
absl::StatusOr<PreparedRun> PrepareNewRun(const std::string& directory, const ExperimentSettings& settings,
                                          const RunStoreOptions& options);

// The run in `directory` as its store last committed it, with the
// experiment the store recorded. NotFound when there is no run store.
absl::StatusOr<PreparedRun> PrepareResumedRun(const std::string& directory);

// RunExperiment with the store attached first (so later observers see a
// generation only once it is committed) and `observers` after it, then the
// output files in run.directory. `evaluator` must evaluate run.settings.problem.
absl::StatusOr<ExperimentResult> RunInDirectory(PreparedRun& run, problem::Evaluator& evaluator,
                                                const std::vector<RunObserver*>& observers = {});

}  // namespace neuroaction::coordinator
