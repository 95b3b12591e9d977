#include "coordinator/morl_pg_run.h"

#include <chrono>
#include <memory>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/metrics/pareto.h"
#include "common/problem/problem_spec.h"
#include "common/problem/problem_spec_hash.h"
#include "common/problem/seed_derivation.h"
#include "common/status/status_macros.h"
#include "coordinator/front.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

nlohmann::ordered_json Rows(const Eigen::MatrixXd& matrix) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index k = 0; k < matrix.cols(); ++k) row.push_back(matrix(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

absl::StatusOr<GenerationRecord> Record(int64_t generation, int64_t episodes, int episodes_per_evaluation,
                                        const Eigen::MatrixXd& objectives, const Eigen::VectorXd& reference,
                                        double seconds, std::vector<uint64_t> seeds) {
  GenerationRecord record;
  record.generation = generation;
  record.evaluations = episodes / episodes_per_evaluation;
  ASSIGN_OR_RETURN(record.hypervolume, FrontHypervolume(objectives, reference));
  ASSIGN_OR_RETURN(const std::vector<int> non_dominated, metrics::NonDominatedIndices(objectives));
  record.front_size = static_cast<int>(non_dominated.size());
  record.seconds = seconds;
  record.episode_seeds = std::move(seeds);
  return record;
}

}  // namespace

absl::StatusOr<ExperimentSettings> MorlPgRunSettings(const ExperimentSettings& comparison,
                                                     const baseline::MorlPgSettings& morl_pg,
                                                     const MorlPgNetwork& network) {
  RETURN_IF_ERROR(baseline::ValidateMorlPgSettings(morl_pg));
  if (comparison.objective_set != problem::ObjectiveSet::kPaper) {
    // Its scalarisation weighs the paper's three reward components.
    return absl::InvalidArgumentError(absl::StrCat("MORL-PG: objective_set \"",
                                                   problem::ObjectiveSetName(comparison.objective_set),
                                                   "\", expected \"paper\" (the baseline scalarises its three objectives)"));
  }
  ExperimentSettings settings = comparison;
  settings.algorithm = baseline::kMorlPgName;
  settings.algorithm_parameters.Clear();
  absl::StatusOr<policy::PolicyArchitecture> architecture =
      problem::ArchitectureFor(comparison.problem.env, network.hidden_sizes, network.activation);
  if (!architecture.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("MORL-PG network: ", architecture.status().message()));
  }
  settings.problem.architecture = *std::move(architecture);
  // Scored deterministically (argmax), as README "MORL-PG, the gradient baseline" says.
  settings.problem.stochastic_actions = false;
  ASSIGN_OR_RETURN(const Eigen::MatrixXd weights, baseline::MorlPgWeights(morl_pg.weight_vectors));
  settings.population = static_cast<int>(weights.rows());
  RETURN_IF_ERROR(problem::ValidateProblemSpec(settings.problem));
  return settings;
}

absl::StatusOr<MorlPgRun> RunMorlPg(const ExperimentSettings& settings, const baseline::MorlPgSettings& morl_pg,
                                    problem::Evaluator& evaluator, int threads) {
  const auto start = std::chrono::steady_clock::now();
  RETURN_IF_ERROR(problem::CheckSameProblem(settings.problem, evaluator.spec(), "MORL-PG run"));
  baseline::MorlPgSettings scored = morl_pg;
  scored.scoring_episodes = settings.episodes_per_evaluation;
  ASSIGN_OR_RETURN(const std::unique_ptr<baseline::MorlPgTrainer> trainer,
                   baseline::MorlPgTrainer::Create(settings.problem, scored, settings.seed, threads));
  MorlPgRun run;
  run.budget = trainer->budget();
  run.weights = trainer->weights();
  spdlog::info("{}: {} weight vectors, {} updates of {} episodes each, {} training + {} scoring episodes of {}",
               settings.algorithm, run.budget.policies, run.budget.updates, scored.batch_episodes,
               run.budget.training_episodes, run.budget.scoring_episodes, scored.episode_budget);
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  ExperimentResult& result = run.result;
  while (!trainer->done()) {
    ASSIGN_OR_RETURN(const baseline::MorlPgUpdate update, trainer->RunUpdate());
    ASSIGN_OR_RETURN(GenerationRecord record,
                     Record(update.update, update.training_episodes, settings.episodes_per_evaluation,
                            update.batch_objectives, settings.reference_point, elapsed(), update.seeds));
    spdlog::info("update {}/{}  episodes {}  batch hv {:.6g}  front {}", update.update, run.budget.updates,
                 update.training_episodes, record.hypervolume, record.front_size);
    result.history.push_back(std::move(record));
  }

  const Eigen::MatrixXd parameters = trainer->Parameters();
  const int64_t scoring_generation = run.budget.updates + 1;
  std::vector<uint64_t> scoring_seeds =
      problem::TrainingSeeds(settings.seed, scoring_generation, settings.episodes_per_evaluation);
  ASSIGN_OR_RETURN(const problem::BatchEvaluation scores, evaluator.Evaluate(parameters, scoring_seeds, {}));
  ASSIGN_OR_RETURN(const Front front, ExtractFront(parameters, scores.objectives));
  run.front_learners = front.rows;

  result.population = run.budget.policies;
  result.training_episodes = run.budget.total_episodes;
  result.evaluations = run.budget.total_episodes / settings.episodes_per_evaluation;
  RETURN_IF_ERROR(ScoreFront(settings, front, evaluator, result));
  ASSIGN_OR_RETURN(GenerationRecord last,
                   Record(scoring_generation, run.budget.total_episodes, settings.episodes_per_evaluation,
                          front.objectives, settings.reference_point, elapsed(), std::move(scoring_seeds)));
  result.history.push_back(std::move(last));
  result.generations = static_cast<int64_t>(result.history.size());
  result.wall_seconds = elapsed();
  spdlog::info("done in {:.2f} s: front {} of {} policies, hv_train {:.6g}, hv_test {:.6g}", result.wall_seconds,
               result.front.size(), run.budget.policies, result.hv_train, result.hv_test);
  return run;
}

nlohmann::ordered_json MorlPgSettingsJson(const baseline::MorlPgSettings& morl_pg, const MorlPgNetwork& network) {
  nlohmann::ordered_json hidden = nlohmann::ordered_json::array();
  for (int width : network.hidden_sizes) hidden.push_back(width);
  return {
      {"weight_vectors", morl_pg.weight_vectors},
      {"episode_budget", morl_pg.episode_budget},
      {"batch_episodes", morl_pg.batch_episodes},
      {"learning_rate", morl_pg.reinforce.adam.learning_rate},
      {"adam_beta1", morl_pg.reinforce.adam.beta1},
      {"adam_beta2", morl_pg.reinforce.adam.beta2},
      {"adam_epsilon", morl_pg.reinforce.adam.epsilon},
      {"discount", morl_pg.reinforce.discount},
      {"hidden_sizes", hidden},
      {"activation", policy::ActivationName(network.activation)},
  };
}

nlohmann::ordered_json MorlPgSummary(const baseline::MorlPgSettings& morl_pg, const MorlPgNetwork& network,
                                     const MorlPgRun& run) {
  nlohmann::ordered_json summary = {{"method", baseline::kMorlPgName}};
  const nlohmann::ordered_json settings = MorlPgSettingsJson(morl_pg, network);
  for (const auto& [key, value] : settings.items()) summary[key] = value;
  Eigen::MatrixXd front_weights(static_cast<Eigen::Index>(run.front_learners.size()), run.weights.cols());
  for (size_t i = 0; i < run.front_learners.size(); ++i) {
    front_weights.row(static_cast<Eigen::Index>(i)) = run.weights.row(run.front_learners[i]);
  }
  summary["policies"] = run.budget.policies;
  summary["updates"] = run.budget.updates;
  summary["training_episodes"] = run.budget.training_episodes;
  summary["scoring_episodes"] = run.budget.scoring_episodes;
  summary["total_episodes"] = run.budget.total_episodes;
  summary["weights"] = Rows(run.weights);
  summary["front_weights"] = Rows(front_weights);
  return summary;
}

}  // namespace neuroaction::coordinator
