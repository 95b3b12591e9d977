#include "common/baseline/morl_pg.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/metrics/number_format.h"
#include "common/moea/reference_directions.h"
#include "common/policy/initialization.h"
#include "common/problem/objectives.h"
#include "common/problem/seed_derivation.h"

namespace neuroaction::baseline {
namespace {

constexpr int kMaxWeightVectors = 10000;

absl::Status SettingError(const char* field, const std::string& value, const char* expected) {
  return absl::InvalidArgumentError(absl::StrCat("MORL-PG ", field, " = ", value, ": expected ", expected));
}

}  // namespace

absl::Status ValidateMorlPgSettings(const MorlPgSettings& settings) {
  if (settings.weight_vectors < 1 || settings.weight_vectors > kMaxWeightVectors) {
    return SettingError("weight_vectors", absl::StrCat(settings.weight_vectors), "an integer in [1, 10000]");
  }
  if (settings.episode_budget < 1) {
    return SettingError("episode_budget", absl::StrCat(settings.episode_budget), "an integer >= 1");
  }
  if (settings.scoring_episodes < 1) {
    return SettingError("scoring_episodes", absl::StrCat(settings.scoring_episodes), "an integer >= 1");
  }
  if (settings.batch_episodes < 1) {
    return SettingError("batch_episodes", absl::StrCat(settings.batch_episodes), "an integer >= 1");
  }
  if (absl::Status s = ValidateAdamSettings(settings.reinforce.adam); !s.ok()) return s;
  if (!(settings.reinforce.discount >= 0.0 && settings.reinforce.discount <= 1.0)) {
    return SettingError("discount", metrics::FormatNumber(settings.reinforce.discount), "a number in [0, 1]");
  }
  return absl::OkStatus();
}

absl::StatusOr<Eigen::MatrixXd> MorlPgWeights(int requested) {
  return moea::UniformDirections(requested, problem::kObjectiveCount);
}

absl::StatusOr<MorlPgBudget> PlanMorlPgBudget(const MorlPgSettings& settings, int policies) {
  MorlPgBudget budget;
  budget.policies = policies;
  budget.scoring_episodes = static_cast<int64_t>(policies) * settings.scoring_episodes;
  budget.episodes_per_policy = (settings.episode_budget - budget.scoring_episodes) / policies;
  if (budget.episodes_per_policy < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "MORL-PG episode_budget = ", settings.episode_budget, " leaves no training episode for ", policies,
        " policies after ", budget.scoring_episodes, " scoring episodes; expected at least ",
        budget.scoring_episodes + policies));
  }
  budget.updates = static_cast<int>((budget.episodes_per_policy + settings.batch_episodes - 1) / settings.batch_episodes);
  budget.training_episodes = budget.episodes_per_policy * policies;
  budget.total_episodes = budget.training_episodes + budget.scoring_episodes;
  return budget;
}

absl::StatusOr<std::unique_ptr<MorlPgTrainer>> MorlPgTrainer::Create(const problem::ProblemSpec& spec,
                                                                     const MorlPgSettings& settings,
                                                                     uint64_t run_seed, int threads) {
  if (threads < 1 || threads > 1024) {
    return absl::InvalidArgumentError(absl::StrCat("MORL-PG threads = ", threads, ": expected 1..1024"));
  }
  if (absl::Status s = ValidateMorlPgSettings(settings); !s.ok()) return s;
  if (absl::Status s = problem::ValidateProblemSpec(spec); !s.ok()) return s;
  absl::StatusOr<Eigen::MatrixXd> weights = MorlPgWeights(settings.weight_vectors);
  if (!weights.ok()) return weights.status();
  const int policies = static_cast<int>(weights->rows());
  absl::StatusOr<MorlPgBudget> budget = PlanMorlPgBudget(settings, policies);
  if (!budget.ok()) return budget.status();

  std::vector<ReinforceLearner> learners;
  learners.reserve(static_cast<size_t>(policies));
  for (int k = 0; k < policies; ++k) {
    const uint64_t index = static_cast<uint64_t>(k);
    absl::StatusOr<policy::MlpPolicy> initial = policy::InitialPolicy(
        spec.architecture, problem::DeriveSeed(run_seed, problem::SeedStream::kPolicyGradient, index, 0));
    if (!initial.ok()) return initial.status();
    absl::StatusOr<ReinforceLearner> learner =
        ReinforceLearner::Create(spec, weights->row(k).transpose(), settings.reinforce, *initial,
                                 problem::DeriveSeed(run_seed, problem::SeedStream::kPolicyGradient, index, 1));
    if (!learner.ok()) return learner.status();
    learners.push_back(*std::move(learner));
  }
  return std::unique_ptr<MorlPgTrainer>(
      new MorlPgTrainer(spec, settings, run_seed, threads, *std::move(weights), *budget, std::move(learners)));
}

MorlPgTrainer::MorlPgTrainer(const problem::ProblemSpec& spec, const MorlPgSettings& settings, uint64_t run_seed,
                             int threads, Eigen::MatrixXd weights, MorlPgBudget budget,
                             std::vector<ReinforceLearner> learners)
    : spec_(spec),
      settings_(settings),
      run_seed_(run_seed),
      weights_(std::move(weights)),
      budget_(budget),
      learners_(std::move(learners)),
      pool_(std::min(threads, budget.policies)) {
  // Create validated the spec, so every Env can be made.
  for (int t = 0; t < pool_.size(); ++t) {
    envs_.push_back(std::make_unique<highway::Env>(highway::Env::Create(spec_.env).value()));
  }
}

absl::StatusOr<MorlPgUpdate> MorlPgTrainer::RunUpdate() {
  if (done()) {
    return absl::FailedPreconditionError(
        absl::StrCat("MORL-PG training is complete (", budget_.updates, " updates)"));
  }
  MorlPgUpdate update;
  update.update = completed_updates_ + 1;
  const int64_t used = static_cast<int64_t>(completed_updates_) * settings_.batch_episodes;
  const int batch = static_cast<int>(std::min<int64_t>(settings_.batch_episodes, budget_.episodes_per_policy - used));
  update.seeds = problem::TrainingSeeds(run_seed_, update.update, batch);

  std::vector<std::optional<absl::StatusOr<ReinforceBatch>>> results(learners_.size());
  pool_.ParallelFor(static_cast<int64_t>(learners_.size()), [&](int worker, int64_t k) {
    results[static_cast<size_t>(k)] =
        learners_[static_cast<size_t>(k)].Update(*envs_[static_cast<size_t>(worker)], update.seeds);
  });
  update.batch_objectives.resize(budget_.policies, problem::kObjectiveCount);
  update.batch_returns.resize(budget_.policies);
  for (int k = 0; k < budget_.policies; ++k) {
    const absl::StatusOr<ReinforceBatch>& result = *results[static_cast<size_t>(k)];
    if (!result.ok()) {
      return absl::Status(result.status().code(),
                          absl::StrCat("MORL-PG policy ", k, ", update ", update.update, ": ", result.status().message()));
    }
    update.batch_objectives.row(k) = result->mean_objectives.transpose();
    update.batch_returns[k] = result->mean_return;
  }
  ++completed_updates_;
  training_episodes_ += static_cast<int64_t>(batch) * budget_.policies;
  update.training_episodes = training_episodes_;
  return update;
}

Eigen::MatrixXd MorlPgTrainer::Parameters() const {
  Eigen::MatrixXd parameters(static_cast<Eigen::Index>(learners_.size()), learners_.front().parameters().size());
  for (size_t k = 0; k < learners_.size(); ++k) parameters.row(static_cast<Eigen::Index>(k)) = learners_[k].parameters().transpose();
  return parameters;
}

}  // namespace neuroaction::baseline
