// The record of a run that outlives its process: after every generation it
// commits, atomically, everything needed to continue the run (the checkpoint:
// algorithm state, generation, the history with its episode seeds) together
// with the generation's evaluations, so that a coordinator killed at any
// moment resumes from the last committed generation. The experiment itself
// (its resolved config) is recorded when the store is created.
// Implementation: SqliteRunStore (DIR/run.sqlite, schema in docs/run-store.md).
#pragma once

#include <cstdint>
#include <optional>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/checkpoint.h"
#include "coordinator/experiment_config.h"
#include "coordinator/run_observer.h"

namespace neuroaction::coordinator {

class RunStore {
 public:
  virtual ~RunStore() = default;

  // The experiment the store was created for.
  virtual const ExperimentSettings& settings() const = 0;
  // Whether every evaluation's per-episode outcomes are recorded too.
  virtual bool records_episodes() const = 0;
  // The last committed generation; 0 before the first.
  virtual int64_t committed_generation() const = 0;

  // The run (re)started with these parameters.
  virtual absl::Status Start(const RunStart& start) = 0;
  // Generation committed_generation() + 1, all of it or nothing:
  // FailedPrecondition for another generation, InvalidArgument for a report
  // whose parts disagree (e.g. fewer evaluated_by entries than rows).
  virtual absl::Status CommitGeneration(const GenerationReport& report) = 0;
  // The checkpoint of the last committed generation; nullopt before the first.
  virtual absl::StatusOr<std::optional<Checkpoint>> LoadCheckpoint() = 0;
  // The run ended: finished (with its final front's figures) or failed.
  virtual absl::Status Finish(const RunEnd& outcome) = 0;
};

// Attaches a store to a run: commits every generation and records the
// start and the end. The store must outlive the observer.
class RunStoreObserver final : public RunObserver {
 public:
  explicit RunStoreObserver(RunStore& store) : store_(store) {}

  bool wants_episodes() const override { return store_.records_episodes(); }
  absl::Status OnRunStarted(const RunStart& start) override { return store_.Start(start); }
  absl::Status OnGeneration(const GenerationReport& report) override { return store_.CommitGeneration(report); }
  absl::Status OnRunFinished(const RunEnd& outcome) override { return store_.Finish(outcome); }

 private:
  RunStore& store_;
};

}  // namespace neuroaction::coordinator
