#include "coordinator/generation_loop.h"

#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/algorithm_registry.h"
#include "common/policy/bounds.h"
#include "common/policy/initialization.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/experiment_algorithm.h"

namespace neuroaction::coordinator {
namespace {

// The experiment's algorithm with an SB3-initialised first batch of the
// population size the algorithm uses (the registry's population rule).
absl::StatusOr<std::unique_ptr<moea::Algorithm>> MakeLoopAlgorithm(const ExperimentSettings& settings) {
  const moea::AlgorithmEntry* entry = moea::FindAlgorithm(settings.algorithm);
  if (entry == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat("algorithm '", settings.algorithm, "' is not in the registry"));
  }
  absl::StatusOr<int> population = moea::PopulationFor(*entry, settings.population, problem::kObjectiveCount);
  if (!population.ok()) return population.status();
  if (*population < 1 || *population > settings.evaluations) {
    return absl::InternalError(absl::StrCat("algorithm ", settings.algorithm, " uses a population of ", *population,
                                            " for a budget of ", settings.evaluations, " evaluations"));
  }
  absl::StatusOr<policy::DecisionBounds> bounds =
      policy::UniformBounds(settings.problem.architecture, settings.lower_bound, settings.upper_bound);
  if (!bounds.ok()) return bounds.status();
  std::mt19937_64 init_rng(problem::DeriveSeed(settings.seed, problem::SeedStream::kInitialPopulation, 0, 0));
  absl::StatusOr<Eigen::MatrixXd> initial =
      policy::InitialPopulation(settings.problem.architecture, *bounds, *population, init_rng);
  if (!initial.ok()) return initial.status();
  return MakeExperimentAlgorithm(settings, problem::DeriveSeed(settings.seed, problem::SeedStream::kAlgorithm, 0, 0),
                                 *initial);
}

}  // namespace

absl::StatusOr<std::unique_ptr<GenerationLoop>> GenerationLoop::Create(const ExperimentSettings& settings,
                                                                       problem::Evaluator& evaluator) {
  if (problem::ProblemSpecToJson(evaluator.spec()) != problem::ProblemSpecToJson(settings.problem)) {
    return absl::InvalidArgumentError("generation loop: the evaluator's problem differs from the experiment's");
  }
  absl::StatusOr<std::unique_ptr<moea::Algorithm>> algorithm = MakeLoopAlgorithm(settings);
  if (!algorithm.ok()) return algorithm.status();
  return std::unique_ptr<GenerationLoop>(new GenerationLoop(settings, evaluator, *std::move(algorithm)));
}

GenerationLoop::GenerationLoop(const ExperimentSettings& settings, problem::Evaluator& evaluator,
                               std::unique_ptr<moea::Algorithm> algorithm)
    : settings_(settings),
      evaluator_(evaluator),
      algorithm_(std::move(algorithm)),
      population_(algorithm_->PopulationSize()),
      planned_generations_(settings.evaluations / algorithm_->PopulationSize()),
      start_(std::chrono::steady_clock::now()) {}

absl::StatusOr<GenerationRecord> GenerationLoop::RunGeneration() {
  if (done()) {
    return absl::FailedPreconditionError(
        absl::StrCat("all ", planned_generations_, " generations of the budget have run"));
  }
  GenerationRecord record;
  record.generation = completed_generations() + 1;
  record.episode_seeds =
      problem::TrainingSeeds(settings_.seed, record.generation, settings_.episodes_per_evaluation);

  absl::StatusOr<moea::DecisionMatrix> batch = algorithm_->Ask();
  if (!batch.ok()) return batch.status();
  absl::StatusOr<problem::BatchEvaluation> evaluated = evaluator_.Evaluate(*batch, record.episode_seeds, {});
  if (!evaluated.ok()) {
    return absl::Status(evaluated.status().code(), absl::StrCat("generation ", record.generation, ": ",
                                                                evaluated.status().message()));
  }
  moea::Evaluations told;
  told.objectives = std::move(evaluated->objectives);
  if (absl::Status s = algorithm_->Tell(*batch, told); !s.ok()) return s;

  absl::StatusOr<Front> front = CurrentFront();
  if (!front.ok()) return front.status();
  absl::StatusOr<double> hypervolume = FrontHypervolume(front->objectives, settings_.reference_point);
  if (!hypervolume.ok()) return hypervolume.status();
  record.evaluations = algorithm_->EvaluationCount();
  record.hypervolume = *hypervolume;
  record.front_size = static_cast<int>(front->rows.size());
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  history_.push_back(record);
  return record;
}

absl::StatusOr<Front> GenerationLoop::CurrentFront() const {
  if (history_.empty() && algorithm_->PopulationObjectives().rows() == 0) return Front{};
  return ExtractFront(algorithm_->PopulationDecisions(), algorithm_->PopulationObjectives());
}

}  // namespace neuroaction::coordinator
