#include "common/problem/local/local_evaluator.h"

#include <chrono>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/policy/encoding.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/local/policy_evaluation.h"

namespace neuroaction::problem {
namespace {

// How often an abandonable batch asks whether to go on: an episode takes
// milliseconds, so a cancelled batch costs at most a few more.
constexpr std::chrono::milliseconds kAbandonPoll{2};

}  // namespace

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
  const std::vector<std::span<const uint64_t>> seeds_per_row(static_cast<size_t>(decisions.rows()), seeds);
  return EvaluateEach(decisions, seeds_per_row, options);
}

absl::StatusOr<BatchEvaluation> LocalEvaluator::EvaluateEach(const Eigen::MatrixXd& decisions,
                                                             std::span<const std::span<const uint64_t>> seeds_per_row,
                                                             const BatchOptions& options,
                                                             const std::function<bool()>& abandon) {
  const int64_t dimension = policy::ParameterCount(spec_.architecture);
  if (decisions.rows() > 0 && decisions.cols() != dimension) {
    return absl::InvalidArgumentError(absl::StrCat("Evaluate: decision vectors have ", decisions.cols(),
                                                   " columns, expected ", dimension, " (",
                                                   policy::DescribeArchitecture(spec_.architecture), ")"));
  }
  const int64_t rows = decisions.rows();
  if (static_cast<int64_t>(seeds_per_row.size()) != rows) {
    return absl::InvalidArgumentError(absl::StrCat("Evaluate: ", seeds_per_row.size(), " seed lists for ", rows,
                                                   " decision rows, expected one per row"));
  }

  // Decoding is microseconds per row; doing it up front keeps each episode
  // task free of shared mutable state. Task k is episode `seed` of `row`.
  std::vector<policy::MlpPolicy> policies;
  policies.reserve(static_cast<size_t>(rows));
  struct Task {
    int64_t row;
    size_t seed;
  };
  std::vector<Task> tasks;
  std::vector<size_t> first_task;  // per row
  for (int64_t i = 0; i < rows; ++i) {
    if (seeds_per_row[static_cast<size_t>(i)].empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("Evaluate: decision row ", i, " has no episode seeds, expected at least one"));
    }
    const Eigen::VectorXd row = decisions.row(i).transpose();
    absl::StatusOr<policy::MlpPolicy> decoded =
        policy::DecodePolicy(spec_.architecture, std::span<const double>(row.data(), static_cast<size_t>(row.size())));
    if (!decoded.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("decision row ", i, ": ", decoded.status().message()));
    }
    policies.push_back(*std::move(decoded));
    first_task.push_back(tasks.size());
    for (size_t j = 0; j < seeds_per_row[static_cast<size_t>(i)].size(); ++j) tasks.push_back(Task{i, j});
  }

  std::vector<std::optional<absl::StatusOr<EpisodeOutcome>>> outcomes(tasks.size());
  const std::function<void(int, int64_t)> run = [&](int worker, int64_t k) {
    const Task& task = tasks[static_cast<size_t>(k)];
    outcomes[static_cast<size_t>(k)] =
        RunEpisode(policies[static_cast<size_t>(task.row)], *envs_[static_cast<size_t>(worker)],
                   seeds_per_row[static_cast<size_t>(task.row)][task.seed], spec_.stochastic_actions);
  };
  if (!pool_.ParallelFor(static_cast<int64_t>(tasks.size()), run, abandon, kAbandonPoll)) {
    int64_t ran = 0;
    for (const auto& outcome : outcomes) ran += outcome.has_value() ? 1 : 0;
    return absl::CancelledError(
        absl::StrCat("Evaluate: abandoned by its caller after ", ran, " of ", tasks.size(), " episodes"));
  }

  BatchEvaluation batch;
  batch.objectives.resize(rows, kObjectiveCount);
  const Eigen::Vector3d weights = ObjectiveWeights(spec_.scaling, spec_.env);
  std::vector<EpisodeOutcome> episodes;
  for (int64_t i = 0; i < rows; ++i) {
    const std::span<const uint64_t> seeds = seeds_per_row[static_cast<size_t>(i)];
    episodes.clear();
    for (size_t j = 0; j < seeds.size(); ++j) {
      const absl::StatusOr<EpisodeOutcome>& outcome = *outcomes[first_task[static_cast<size_t>(i)] + j];
      if (!outcome.ok()) {
        return absl::Status(outcome.status().code(), absl::StrCat("decision row ", i, ", seed ", seeds[j], ": ",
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
