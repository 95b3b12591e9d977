#include "common/problem/local/local_evaluator.h"

#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/policy/encoding.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/local/policy_evaluation.h"

namespace neuroaction::problem {

absl::StatusOr<std::unique_ptr<LocalEvaluator>> LocalEvaluator::Create(const ProblemSpec& spec, int threads) {
  if (threads < 1 || threads > 1024) {
    return absl::InvalidArgumentError(absl::StrCat("local evaluator threads = ", threads, ", expected 1..1024"));
  }
  if (absl::Status status = ValidateProblemSpec(spec); !status.ok()) return status;
  return std::unique_ptr<LocalEvaluator>(new LocalEvaluator(spec, threads));
}

LocalEvaluator::LocalEvaluator(const ProblemSpec& spec, int threads) : spec_(spec), pool_(threads) {
  envs_.reserve(static_cast<size_t>(threads));
  // Create validated the spec, so every Env can be made.
  for (int t = 0; t < threads; ++t) envs_.push_back(std::make_unique<highway::Env>(highway::Env::Create(spec_.env).value()));
}

absl::StatusOr<BatchEvaluation> LocalEvaluator::Evaluate(const Eigen::MatrixXd& decisions,
                                                         std::span<const uint64_t> seeds,
                                                         const BatchOptions& options) {
  if (seeds.empty()) return absl::InvalidArgumentError("Evaluate: no episode seeds, expected at least one");
  const int64_t dimension = policy::ParameterCount(spec_.architecture);
  if (decisions.rows() > 0 && decisions.cols() != dimension) {
    return absl::InvalidArgumentError(absl::StrCat("Evaluate: decision vectors have ", decisions.cols(),
                                                   " columns, expected ", dimension, " (",
                                                   policy::DescribeArchitecture(spec_.architecture), ")"));
  }
  const int64_t rows = decisions.rows();
  const int64_t episodes_per_row = static_cast<int64_t>(seeds.size());

  // Decoding is microseconds per row; doing it up front keeps each episode
  // task free of shared mutable state.
  std::vector<policy::MlpPolicy> policies;
  policies.reserve(static_cast<size_t>(rows));
  for (int64_t i = 0; i < rows; ++i) {
    const Eigen::VectorXd row = decisions.row(i).transpose();
    absl::StatusOr<policy::MlpPolicy> decoded =
        policy::DecodePolicy(spec_.architecture, std::span<const double>(row.data(), static_cast<size_t>(row.size())));
    if (!decoded.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("decision row ", i, ": ", decoded.status().message()));
    }
    policies.push_back(*std::move(decoded));
  }

  std::vector<std::optional<absl::StatusOr<EpisodeOutcome>>> outcomes(static_cast<size_t>(rows * episodes_per_row));
  pool_.ParallelFor(rows * episodes_per_row, [&](int worker, int64_t task) {
    const int64_t row = task / episodes_per_row;
    const uint64_t seed = seeds[static_cast<size_t>(task % episodes_per_row)];
    outcomes[static_cast<size_t>(task)] = RunEpisode(policies[static_cast<size_t>(row)],
                                                     *envs_[static_cast<size_t>(worker)], seed,
                                                     spec_.stochastic_actions);
  });

  BatchEvaluation batch;
  batch.objectives.resize(rows, kObjectiveCount);
  const Eigen::Vector3d weights = ObjectiveWeights(spec_.scaling, spec_.env);
  std::vector<EpisodeOutcome> episodes;
  episodes.reserve(static_cast<size_t>(episodes_per_row));
  for (int64_t i = 0; i < rows; ++i) {
    episodes.clear();
    for (int64_t j = 0; j < episodes_per_row; ++j) {
      const absl::StatusOr<EpisodeOutcome>& outcome = *outcomes[static_cast<size_t>(i * episodes_per_row + j)];
      if (!outcome.ok()) {
        return absl::Status(outcome.status().code(),
                            absl::StrCat("decision row ", i, ", seed ", seeds[static_cast<size_t>(j)], ": ",
                                         outcome.status().message()));
      }
      episodes.push_back(*outcome);
    }
    batch.objectives.row(i) = ObjectivesFromEpisodes(episodes, weights).transpose();
    if (options.include_episodes) batch.episodes.push_back(episodes);
  }
  return batch;
}

}  // namespace neuroaction::problem
