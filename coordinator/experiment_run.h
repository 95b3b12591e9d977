// A whole experiment on one evaluator: the generation loop to the end of the
// budget, one progress line per generation (spdlog), then the final front
// re-evaluated on the held-out test seeds.
#pragma once

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "coordinator/experiment_config.h"
#include "coordinator/front.h"
#include "coordinator/checkpoint.h"
#include "coordinator/generation_loop.h"
#include "coordinator/run_observer.h"

namespace neuroaction::coordinator {

struct FrontPolicy {
  int id = 0;  // position in the front, 0-based; names policies/<id>.safetensors
  Eigen::VectorXd decision;
  // The objective set's columns (ColumnNamesOf: objectives, then constraints).
  Eigen::VectorXd train_objectives;  // as the algorithm holds them (training seeds)
  Eigen::VectorXd test_objectives;   // mean over the test seeds
};

struct ExperimentResult {
  int population = 0;  // actually used
  int64_t evaluations = 0;  // performed
  // Episodes driven on training seeds: evaluations x episodes_per_evaluation
  // for a MOEA; the sample cost that equal-cost comparisons hold fixed.
  int64_t training_episodes = 0;
  int64_t generations = 0;
  // HV of the front's training objectives and of the same policies' test
  // objectives; under a constraint, of the members feasible on that set.
  double hv_train = 0;
  double hv_test = 0;
  std::vector<FrontPolicy> front;
  std::vector<GenerationRecord> history;
  std::vector<uint64_t> test_seeds;
  double wall_seconds = 0;  // whole run including the test re-evaluation
};

// `evaluator` must evaluate settings.problem.
// The reporting step every run ends with: result.front (the members of
// `front` in order, with their training objectives) re-evaluated through
// `evaluator` on TestSeeds(settings.seed, settings.test_seeds), and
// result.test_seeds, hv_train and hv_test.
absl::Status ScoreFront(const ExperimentSettings& settings, const Front& front, problem::Evaluator& evaluator,
                        ExperimentResult& result);

struct RunOptions {
  // Attached to the generation loop in this order (not owned); they also
  // hear when the run starts and when it ends, failed runs included.
  std::vector<RunObserver*> observers;
  // Continue from this checkpoint instead of starting afresh (not owned).
  const Checkpoint* resume_from = nullptr;
};

absl::StatusOr<ExperimentResult> RunExperiment(const ExperimentSettings& settings, problem::Evaluator& evaluator,
                                               const RunOptions& options = {});

}  // namespace neuroaction::coordinator
