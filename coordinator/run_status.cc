#include "coordinator/run_status.h"

#include <utility>

namespace neuroaction::coordinator {

RunStatusBoard::RunStatusBoard(std::string run_id, std::string algorithm, int64_t evaluations_budget,
                               bool checkpointed)
    : checkpointed_(checkpointed) {
  status_.set_run_id(std::move(run_id));
  status_.set_algorithm(std::move(algorithm));
  status_.set_evaluations_budget(evaluations_budget);
}

absl::Status RunStatusBoard::OnRunStarted(const RunStart& start) {
  std::lock_guard lock(mu_);
  status_.set_algorithm(start.algorithm);
  status_.set_generations(start.planned_generations);
  status_.set_generation(start.completed_generations);
  status_.set_evaluations(start.completed_evaluations);
  if (checkpointed_) status_.set_checkpoint_generation(start.completed_generations);
  return absl::OkStatus();
}

absl::Status RunStatusBoard::OnGeneration(const GenerationReport& report) {
  RecordGeneration(report.record.generation, report.record.evaluations, report.record.hypervolume,
                   report.record.front_size);
  if (checkpointed_) RecordCheckpoint(report.record.generation);
  return absl::OkStatus();
}

absl::Status RunStatusBoard::OnRunFinished(const RunEnd& outcome) {
  if (outcome.status.ok()) {
    Finish();
  } else {
    Fail(std::string(outcome.status.message()));
  }
  return absl::OkStatus();
}

void RunStatusBoard::RecordGeneration(int64_t generation, int64_t evaluations, double hypervolume,
                                      int front_size) {
  std::lock_guard lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (first_generation_here_ == 0) {
    first_generation_here_ = generation;
    first_generation_time_ = now;
  }
  status_.set_generation(generation);
  status_.set_evaluations(evaluations);
  status_.set_hypervolume(hypervolume);
  status_.set_front_size(front_size);
  // The mean time of the generations this process has seen end, after its
  // first one (whose start it may not know), times those still to run.
  const int64_t measured = generation - first_generation_here_;
  const double elapsed = std::chrono::duration<double>(now - first_generation_time_).count();
  const int64_t remaining = status_.generations() - generation;
  status_.set_eta_seconds(measured > 0 ? elapsed / static_cast<double>(measured) * static_cast<double>(remaining)
                                       : 0.0);
}

void RunStatusBoard::RecordCheckpoint(int64_t generation) {
  std::lock_guard lock(mu_);
  status_.set_checkpoint_generation(generation);
}

void RunStatusBoard::Finish() {
  std::lock_guard lock(mu_);
  finished_ = true;
  status_.set_eta_seconds(0);
}

void RunStatusBoard::Fail(const std::string& error) {
  std::lock_guard lock(mu_);
  if (finished_) return;
  failed_ = true;
  status_.set_error(error);
}

v1::RunStatus RunStatusBoard::Snapshot(bool waiting_for_workers) const {
  std::lock_guard lock(mu_);
  v1::RunStatus status = status_;
  if (finished_) {
    status.set_state("finished");
  } else if (failed_) {
    status.set_state("failed");
  } else {
    status.set_state(waiting_for_workers ? "waiting_for_workers" : "running");
  }
  return status;
}

}  // namespace neuroaction::coordinator
