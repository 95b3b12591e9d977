#include "coordinator/experiment_run.h"

#include <chrono>
#include <utility>

#include "common/problem/objective_set.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/front.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {

absl::Status ScoreFront(const ExperimentSettings& settings, const Front& front, problem::Evaluator& evaluator,
                        ExperimentResult& result) {
  result.test_seeds = problem::TestSeeds(settings.seed, settings.test_seeds);
  spdlog::info("re-evaluating {} front policies on {} test seeds", front.rows.size(), result.test_seeds.size());
  problem::BatchOptions options;
  options.include_episodes = problem::NeedsEpisodes(settings.objective_set);
  absl::StatusOr<problem::BatchEvaluation> test = evaluator.Evaluate(front.decisions, result.test_seeds, options);
  if (!test.ok()) return test.status();
  absl::StatusOr<problem::SetEvaluation> test_set = problem::ApplyObjectiveSet(settings.objective_set, *test);
  if (!test_set.ok()) return test_set.status();
  const bool constrained = !problem::ConstraintNamesOf(settings.objective_set).empty();
  Front train = front;
  if (constrained && train.violations.size() != train.objectives.rows()) {
    train.violations = Eigen::VectorXd::Zero(train.objectives.rows());
  }

  for (Eigen::Index i = 0; i < front.decisions.rows(); ++i) {
    FrontPolicy member;
    member.id = static_cast<int>(i);
    member.decision = front.decisions.row(i).transpose();
    member.train_objectives = front.objectives.row(i).transpose();
    if (constrained) {
      member.train_objectives.conservativeResize(member.train_objectives.size() + 1);
      member.train_objectives[member.train_objectives.size() - 1] = train.violations[i];
    }
    member.test_objectives = test_set->columns.row(i).transpose();
    result.front.push_back(std::move(member));
  }
  if (!constrained) train.violations.resize(0);
  absl::StatusOr<double> hv_train = FeasibleFrontHypervolume(train, settings.reference_point);
  if (!hv_train.ok()) return hv_train.status();
  // Some test vectors may dominate others; hypervolume ignores dominated points,
  // so this is the HV of their non-dominated subset.
  Front tested;
  tested.objectives = test_set->objectives;
  tested.violations = test_set->violations;
  absl::StatusOr<double> hv_test = FeasibleFrontHypervolume(tested, settings.reference_point);
  if (!hv_test.ok()) return hv_test.status();
  result.hv_train = *hv_train;
  result.hv_test = *hv_test;
  return absl::OkStatus();
}

namespace {

// RunExperiment up to the end of the run, the observers' start and
// generation calls included.
absl::Status RunToEnd(const ExperimentSettings& settings, problem::Evaluator& evaluator, const RunOptions& options,
                      ExperimentResult& result) {
  auto start = std::chrono::steady_clock::now();
  absl::StatusOr<std::unique_ptr<GenerationLoop>> loop =
      options.resume_from == nullptr ? GenerationLoop::Create(settings, evaluator)
                                     : GenerationLoop::Resume(settings, evaluator, *options.resume_from);
  if (!loop.ok()) return loop.status();
  if (!(*loop)->history().empty()) {
    start -= std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>((*loop)->history().back().seconds));
  }
  spdlog::info("{}: population {} (requested {}), {} generations = {} of {} evaluations, {} episodes each",
               settings.algorithm, (*loop)->population(), settings.population, (*loop)->planned_generations(),
               (*loop)->planned_evaluations(), settings.evaluations,
               settings.episodes_per_evaluation);
  if (settings.noise_handling != NoiseHandling::kNone) {
    spdlog::info("noise handling {}: every generation after the first also re-evaluates the population",
                 NoiseHandlingName(settings.noise_handling));
  }
  if (options.resume_from != nullptr) {
    spdlog::info("resuming after generation {} of {}", (*loop)->completed_generations(),
                 (*loop)->planned_generations());
  }
  const RunStart run_start{.algorithm = settings.algorithm,
                           .population = (*loop)->population(),
                           .planned_generations = (*loop)->planned_generations(),
                           .completed_generations = (*loop)->completed_generations(),
                           .completed_evaluations = (*loop)->EvaluationsAfter((*loop)->completed_generations())};
  for (RunObserver* observer : options.observers) {
    if (absl::Status s = observer->OnRunStarted(run_start); !s.ok()) return s;
    (*loop)->AddObserver(*observer);
  }

  const int64_t resumed_evaluations = (*loop)->EvaluationsAfter((*loop)->completed_generations());
  result.generations = (*loop)->completed_generations();
  result.evaluations = resumed_evaluations;
  const double resumed_seconds = (*loop)->history().empty() ? 0.0 : (*loop)->history().back().seconds;
  while (!(*loop)->done()) {
    absl::StatusOr<GenerationRecord> record = (*loop)->RunGeneration();
    if (!record.ok()) return record.status();
    result.generations = record->generation;
    result.evaluations = record->evaluations;
    // The rate of this process, so that a resumed run's ETA is not skewed by
    // the time it was down.
    const double seconds = record->seconds - resumed_seconds;
    const double rate =
        seconds > 0 ? static_cast<double>(record->evaluations - resumed_evaluations) / seconds : 0.0;
    const int64_t remaining = (*loop)->planned_evaluations() - record->evaluations;
    spdlog::info("generation {}/{}  evaluations {}  hv {:.6g}  front {}  {:.1f} evaluations/s  eta {:.1f} s",
                 record->generation, (*loop)->planned_generations(), record->evaluations, record->hypervolume,
                 record->front_size, rate, rate > 0 ? static_cast<double>(remaining) / rate : 0.0);
  }

  result.population = (*loop)->population();
  result.history = (*loop)->history();
  result.training_episodes = result.evaluations * settings.episodes_per_evaluation;
  absl::StatusOr<Front> front = (*loop)->CurrentFront();
  if (!front.ok()) return front.status();

  if (absl::Status s = ScoreFront(settings, *front, evaluator, result); !s.ok()) return s;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("done in {:.2f} s: front {} policies, hv_train {:.6g}, hv_test {:.6g}", result.wall_seconds,
               result.front.size(), result.hv_train, result.hv_test);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ExperimentResult> RunExperiment(const ExperimentSettings& settings, problem::Evaluator& evaluator,
                                               const RunOptions& options) {
  ExperimentResult result;
  absl::Status status = RunToEnd(settings, evaluator, options, result);
  RunEnd outcome;
  outcome.status = status;
  outcome.generations = result.generations;
  outcome.evaluations = result.evaluations;
  if (status.ok()) {
    outcome.front_size = static_cast<int>(result.front.size());
    outcome.hv_train = result.hv_train;
    outcome.hv_test = result.hv_test;
    outcome.wall_seconds = result.wall_seconds;
  }
  for (RunObserver* observer : options.observers) {
    absl::Status s = observer->OnRunFinished(outcome);
    if (status.ok() && !s.ok()) status = s;
  }
  if (!status.ok()) return status;
  return result;
}

}  // namespace neuroaction::coordinator
