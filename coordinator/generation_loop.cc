#include "coordinator/generation_loop.h"

#include <algorithm>
#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/algorithm_registry.h"
#include "common/policy/bounds.h"
#include "common/policy/initialization.h"
#include "common/problem/objective_set.h"
#include "common/problem/objectives.h"
#include "common/problem/problem_spec_hash.h"
#include "common/problem/seed_derivation.h"
#include "common/status/status_macros.h"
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
  absl::StatusOr<int> population =
      moea::PopulationFor(*entry, settings.population, static_cast<int>(settings.reference_point.size()));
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

// Whether generation `generation` re-evaluates the population before telling
// its offspring: with noise handling, all but the first.
bool Remeasures(const ExperimentSettings& settings, int64_t generation) {
  return settings.noise_handling != NoiseHandling::kNone && generation > 1;
}

// Generations the budget pays for (see generation_loop.h).
int64_t GenerationsWithin(const ExperimentSettings& settings, int population) {
  if (settings.noise_handling == NoiseHandling::kNone) return settings.evaluations / population;
  return 1 + (settings.evaluations - population) / (2 * int64_t{population});
}

// The rows of `evaluation` from `first`, `count` of them (violations only
// when the objective set has them).
moea::Evaluations Rows(const problem::SetEvaluation& evaluation, Eigen::Index first, Eigen::Index count) {
  moea::Evaluations rows;
  rows.objectives = evaluation.objectives.middleRows(first, count);
  if (evaluation.violations.size() != 0) rows.constraint_violation = evaluation.violations.segment(first, count);
  return rows;
}

}  // namespace

absl::StatusOr<std::unique_ptr<GenerationLoop>> GenerationLoop::Create(const ExperimentSettings& settings,
                                                                       problem::Evaluator& evaluator) {
  RETURN_IF_ERROR(problem::CheckSameProblem(settings.problem, evaluator.spec(), "generation loop"));
  absl::StatusOr<std::unique_ptr<moea::Algorithm>> algorithm = MakeLoopAlgorithm(settings);
  if (!algorithm.ok()) return algorithm.status();
  return std::unique_ptr<GenerationLoop>(new GenerationLoop(settings, evaluator, *std::move(algorithm)));
}

absl::StatusOr<std::unique_ptr<GenerationLoop>> GenerationLoop::Resume(const ExperimentSettings& settings,
                                                                       problem::Evaluator& evaluator,
                                                                       const Checkpoint& checkpoint) {
  absl::StatusOr<std::unique_ptr<GenerationLoop>> loop = Create(settings, evaluator);
  if (!loop.ok()) return loop.status();
  if (absl::Status s = (*loop)->Restore(checkpoint); !s.ok()) {
    return absl::Status(s.code(), absl::StrCat("resume: ", s.message()));
  }
  return loop;
}

GenerationLoop::GenerationLoop(const ExperimentSettings& settings, problem::Evaluator& evaluator,
                               std::unique_ptr<moea::Algorithm> algorithm)
    : settings_(settings),
      evaluator_(evaluator),
      algorithm_(std::move(algorithm)),
      population_(algorithm_->PopulationSize()),
      planned_generations_(GenerationsWithin(settings, algorithm_->PopulationSize())),
      start_(std::chrono::steady_clock::now()) {}

int64_t GenerationLoop::EvaluationsAfter(int64_t generation) const {
  if (generation <= 0) return 0;
  const int64_t remeasuring = settings_.noise_handling == NoiseHandling::kNone ? 0 : generation - 1;
  return (generation + remeasuring) * population_;
}

absl::Status GenerationLoop::Restore(const Checkpoint& checkpoint) {
  const neuroaction::proto::AlgorithmState& state = checkpoint.algorithm_state;
  const std::vector<GenerationRecord>& history = checkpoint.history;
  const int64_t generations = static_cast<int64_t>(history.size());
  if (state.generation() != generations) {
    return absl::InvalidArgumentError(absl::StrCat("the algorithm state is after generation ", state.generation(),
                                                   ", the history has ", generations, " generations"));
  }
  if (generations > planned_generations_) {
    return absl::InvalidArgumentError(absl::StrCat("the history has ", generations, " generations, the budget ",
                                                   planned_generations_));
  }
  for (int64_t g = 1; g <= generations; ++g) {
    const GenerationRecord& record = history[static_cast<size_t>(g - 1)];
    if (record.generation != g || record.evaluations != EvaluationsAfter(g) ||
        record.episode_seeds != problem::TrainingSeeds(settings_.seed, g, settings_.episodes_per_evaluation)) {
      return absl::InvalidArgumentError(
          absl::StrCat("history entry ", g - 1, " (generation ", record.generation, ", ", record.evaluations,
                       " evaluations) is not generation ", g, " of this run (", EvaluationsAfter(g),
                       " evaluations, episode seeds of run seed ", settings_.seed, ")"));
    }
  }
  if (state.evaluations() != generations * population_) {
    return absl::InvalidArgumentError(absl::StrCat("the algorithm state counts ", state.evaluations(),
                                                   " evaluations, the history ", generations * population_));
  }
  if (absl::Status s = algorithm_->RestoreState(state); !s.ok()) return s;
  history_ = history;
  if (!history_.empty()) {
    start_ -= std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(history_.back().seconds));
  }
  return absl::OkStatus();
}

void GenerationLoop::AddObserver(RunObserver& observer) { observers_.push_back(&observer); }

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
  // With noise handling the population is re-evaluated after the offspring.
  const bool remeasure = Remeasures(settings_, record.generation);
  moea::DecisionMatrix with_population;
  if (remeasure) {
    const moea::DecisionMatrix& population = algorithm_->PopulationDecisions();
    with_population.resize(batch->rows() + population.rows(), batch->cols());
    with_population << *batch, population;
  }
  const moea::DecisionMatrix& evaluated_rows = remeasure ? with_population : *batch;
  problem::BatchOptions options;
  options.include_episodes = problem::NeedsEpisodes(settings_.objective_set) ||
                             std::any_of(observers_.begin(), observers_.end(),
                                         [](const RunObserver* observer) { return observer->wants_episodes(); });
  absl::StatusOr<problem::BatchEvaluation> evaluated = evaluator_.Evaluate(evaluated_rows, record.episode_seeds, options);
  if (!evaluated.ok()) {
    return absl::Status(evaluated.status().code(), absl::StrCat("generation ", record.generation, ": ",
                                                                evaluated.status().message()));
  }
  const int64_t first_candidate = EvaluationsAfter(completed_generations());
  absl::StatusOr<problem::SetEvaluation> in_set = problem::ApplyObjectiveSet(settings_.objective_set, *evaluated);
  if (!in_set.ok()) return in_set.status();
  if (remeasure) {
    const moea::Evaluations measured = Rows(*in_set, batch->rows(), evaluated_rows.rows() - batch->rows());
    const moea::Remeasurement rule = settings_.noise_handling == NoiseHandling::kAverage
                                         ? moea::Remeasurement::kAverage
                                         : moea::Remeasurement::kReplace;
    if (absl::Status s = algorithm_->Remeasure(measured, rule); !s.ok()) return s;
  }
  if (absl::Status s = algorithm_->Tell(*batch, Rows(*in_set, 0, batch->rows())); !s.ok()) return s;

  absl::StatusOr<Front> front = CurrentFront();
  if (!front.ok()) return front.status();
  absl::StatusOr<double> hypervolume = FeasibleFrontHypervolume(*front, settings_.reference_point);
  if (!hypervolume.ok()) return hypervolume.status();
  record.evaluations = EvaluationsAfter(record.generation);
  record.hypervolume = *hypervolume;
  record.front_size = static_cast<int>(front->rows.size());
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  history_.push_back(record);
  if (absl::Status s = Report(record, evaluated_rows, first_candidate, *evaluated); !s.ok()) return s;
  return record;
}

absl::Status GenerationLoop::Report(const GenerationRecord& record, const moea::DecisionMatrix& candidates,
                                    int64_t first_candidate, const problem::BatchEvaluation& evaluation) const {
  if (observers_.empty()) return absl::OkStatus();
  neuroaction::proto::AlgorithmState state;
  if (absl::Status s = algorithm_->SaveState(&state); !s.ok()) return s;
  const GenerationReport report{.record = record,
                                .population_decisions = algorithm_->PopulationDecisions(),
                                .population_objectives = algorithm_->PopulationObjectives(),
                                .algorithm_state = state,
                                .first_candidate = first_candidate,
                                .candidates = candidates,
                                .evaluation = evaluation};
  for (RunObserver* observer : observers_) {
    if (absl::Status s = observer->OnGeneration(report); !s.ok()) {
      return absl::Status(s.code(), absl::StrCat("generation ", record.generation, ": ", s.message()));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<Front> GenerationLoop::CurrentFront() const {
  if (history_.empty() && algorithm_->PopulationObjectives().rows() == 0) return Front{};
  return ExtractFront(algorithm_->PopulationDecisions(), algorithm_->PopulationObjectives(),
                      algorithm_->PopulationViolations());
}

}  // namespace neuroaction::coordinator
