// The MOEA generation loop of an experiment, independent of where the
// episodes run: each generation asks the algorithm for a batch, evaluates it
// through an Evaluator on that generation's common episode seeds
// (TrainingSeeds(run seed, generation, E)), tells the algorithm the result
// and records the front's hypervolume. The one-machine mode drives it with a
// LocalEvaluator; a distributed coordinator drives the same loop with a
// remote evaluator.
//
// Budget: the initial population is generation 1 and every generation costs
// one population of evaluations, so a run has floor(evaluations / population
// used) generations and never exceeds the budget (1000 / 50 = 20; with 45
// vectors, 22 generations = 990 evaluations).
//
// Noise handling (settings.noise_handling, "reevaluate" or "average"): every
// generation after the first evaluates its offspring and then the current
// population in one batch on its seeds, hands the population's new values
// to Algorithm::Remeasure (kReplace or kAverage) and tells the offspring, so
// environmental selection compares survivors and offspring on the same
// fresh episodes. Those generations cost two populations, so a run has
// 1 + floor((evaluations - P) / 2P) generations (1000 / 50: 10 = 950
// evaluations); the records, the observers' candidate numbers and the
// training episodes count the re-evaluations.
//
// Initial population: SB3's initialisation (policy::InitialPopulation, one
// draw per individual from a std::mt19937_64 seeded with
// DeriveSeed(run seed, kInitialPopulation, 0, 0)), clipped into the bounds.
// The algorithm's own generator is seeded with DeriveSeed(run seed,
// kAlgorithm, 0, 0).
//
// Between two RunGeneration calls nothing is pending, so a checkpoint is the
// algorithm's SaveState plus history() (checkpoint.h), and Resume from it
// continues the run bit for bit. Observers (run_observer.h) see every
// generation as it completes.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/moea/algorithm.h"
#include "common/problem/evaluator.h"
#include "coordinator/checkpoint.h"
#include "coordinator/experiment_config.h"
#include "coordinator/front.h"
#include "coordinator/generation_record.h"
#include "coordinator/run_observer.h"

namespace neuroaction::coordinator {

class GenerationLoop {
 public:
  // `evaluator` must outlive the loop and evaluate settings.problem.
  static absl::StatusOr<std::unique_ptr<GenerationLoop>> Create(const ExperimentSettings& settings,
                                                                problem::Evaluator& evaluator);

  // The loop of the same settings after checkpoint.history.size()
  // generations: its next RunGeneration gives what that generation of an
  // uninterrupted run gives. InvalidArgument when the checkpoint is not one
  // of this experiment (another algorithm, a history that does not match
  // the algorithm state, the run seed or the budget).
  static absl::StatusOr<std::unique_ptr<GenerationLoop>> Resume(const ExperimentSettings& settings,
                                                                problem::Evaluator& evaluator,
                                                                const Checkpoint& checkpoint);

  // `observer` (not owned) must outlive the loop; called after every later
  // generation.
  void AddObserver(RunObserver& observer);

  // Candidates per generation actually used (see experiment_algorithm.h).
  int population() const { return population_; }
  int64_t planned_generations() const { return planned_generations_; }
  // Evaluations after generation g (re-evaluations included); 0 for g = 0.
  int64_t EvaluationsAfter(int64_t generation) const;
  int64_t planned_evaluations() const { return EvaluationsAfter(planned_generations_); }
  int64_t completed_generations() const { return static_cast<int64_t>(history_.size()); }
  bool done() const { return completed_generations() >= planned_generations_; }

  // Runs the next generation and reports it to every observer;
  // FailedPrecondition when done().
  absl::StatusOr<GenerationRecord> RunGeneration();

  // The current population's front (empty before the first generation).
  absl::StatusOr<Front> CurrentFront() const;

  const std::vector<GenerationRecord>& history() const { return history_; }
  const moea::Algorithm& algorithm() const { return *algorithm_; }
  const ExperimentSettings& settings() const { return settings_; }

 private:
  GenerationLoop(const ExperimentSettings& settings, problem::Evaluator& evaluator,
                 std::unique_ptr<moea::Algorithm> algorithm);

  absl::Status Restore(const Checkpoint& checkpoint);
  absl::Status Report(const GenerationRecord& record, const moea::DecisionMatrix& candidates,
                      int64_t first_candidate, const problem::BatchEvaluation& evaluation) const;

  ExperimentSettings settings_;
  problem::Evaluator& evaluator_;
  std::unique_ptr<moea::Algorithm> algorithm_;
  int population_ = 0;
  int64_t planned_generations_ = 0;
  std::vector<GenerationRecord> history_;
  std::vector<RunObserver*> observers_;
  // Timings count from here; a resumed loop starts it earlier by the
  // checkpoint's seconds, so they continue where the run stopped.
  std::chrono::steady_clock::time_point start_;
};

}  // namespace neuroaction::coordinator
