// Whoever watches a run without the generation loop knowing them: the run
// store that checkpoints it (SQLite), a status service that answers queries
// about it (gRPC). The loop calls every attached observer on its own thread,
// in the order they were attached, after each generation's Tell and before
// the next Ask; RunExperiment calls them when the run starts and ends. An
// observer's error stops the run with that error.
#pragma once

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "common/moea/algorithm.h"
#include "common/problem/evaluator.h"
#include "coordinator/generation_record.h"
#include "proto/moea_state.pb.h"

namespace neuroaction::coordinator {

struct RunStart {
  std::string algorithm;
  int population = 0;  // candidates per generation actually used
  int64_t planned_generations = 0;
  // Generations already completed: 0 for a fresh run, the checkpoint's for
  // a resumed one.
  int64_t completed_generations = 0;
  // Their evaluations (with noise handling, re-evaluations included).
  int64_t completed_evaluations = 0;
};

// Valid for the duration of the OnGeneration call only.
struct GenerationReport {
  const GenerationRecord& record;
  // The population after the generation.
  const moea::DecisionMatrix& population_decisions;
  const moea::ObjectiveMatrix& population_objectives;
  // Algorithm::SaveState after the generation: with the history, everything
  // a run needs to continue (see checkpoint.h).
  const neuroaction::proto::AlgorithmState& algorithm_state;
  // The generation's batch: row i was evaluated as candidate
  // first_candidate + i of the run (candidates are numbered from 0 in
  // evaluation order, so generation g's first is the evaluations before it).
  int64_t first_candidate = 0;
  const moea::DecisionMatrix& candidates;
  // Its objectives; per-episode outcomes when an observer wants them; which
  // worker evaluated each row when the evaluator knows it.
  const problem::BatchEvaluation& evaluation;
};

struct RunEnd {
  absl::Status status;  // OK: the run finished; else why it failed
  int64_t generations = 0;  // completed
  int64_t evaluations = 0;
  // Of the final front; set when status is OK.
  int front_size = 0;
  double hv_train = 0;
  double hv_test = 0;
  double wall_seconds = 0;  // a timing
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;

  // Whether the loop should ask its evaluator for per-episode outcomes (a
  // remote evaluator ships them over the network, so only on request).
  virtual bool wants_episodes() const { return false; }

  virtual absl::Status OnRunStarted(const RunStart& /*start*/) { return absl::OkStatus(); }
  virtual absl::Status OnGeneration(const GenerationReport& report) = 0;
  // Once, when the run has ended, whether it finished or failed.
  virtual absl::Status OnRunFinished(const RunEnd& /*outcome*/) { return absl::OkStatus(); }
};

}  // namespace neuroaction::coordinator
