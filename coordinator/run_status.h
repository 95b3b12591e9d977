// What GetStatus reports about the run itself (neuroaction.v1.RunStatus
// without the workers): its id, algorithm and plan, each finished
// generation's progress, the last checkpoint and how the run ended. It
// watches the run as a RunObserver; the coordinator service reads it from
// its own threads. Thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "coordinator/run_observer.h"
#include "proto/v1/coordinator.pb.h"

namespace neuroaction::coordinator {

class RunStatusBoard final : public RunObserver {
 public:
  // `checkpointed`: a run store observer attached before this one commits
  // each generation, so a generation this board sees is checkpointed.
  RunStatusBoard(std::string run_id, std::string algorithm, int64_t evaluations_budget, bool checkpointed);

  absl::Status OnRunStarted(const RunStart& start) override;
  absl::Status OnGeneration(const GenerationReport& report) override;
  absl::Status OnRunFinished(const RunEnd& outcome) override;

  // A generation finished (1 = the initial population); `evaluations` are
  // cumulative.
  void RecordGeneration(int64_t generation, int64_t evaluations, double hypervolume, int front_size);
  // Generation `generation` is committed to the run store.
  void RecordCheckpoint(int64_t generation);
  void Finish();
  void Fail(const std::string& error);

  // The run's part of the status; `waiting_for_workers` says whether the
  // evaluator is waiting for a worker right now (state waiting_for_workers
  // while the run is neither finished nor failed).
  v1::RunStatus Snapshot(bool waiting_for_workers) const;

 private:
  mutable std::mutex mu_;
  v1::RunStatus status_;
  // Progress measured in this process, for the ETA (a resumed run's earlier
  // generations took their time in another process).
  int64_t first_generation_here_ = 0;
  std::chrono::steady_clock::time_point first_generation_time_{};
  const bool checkpointed_;
  bool finished_ = false;
  bool failed_ = false;
};

}  // namespace neuroaction::coordinator
