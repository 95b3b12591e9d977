#include "common/moea/moead.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/moead_decomposition.h"
#include "common/moea/state.h"

namespace neuroaction::moea {

absl::Status ValidateMoeadParams(const MoeadParams& params) {
  if (absl::Status s = ValidateSetup(params.setup); !s.ok()) return s;
  if (params.neighbourhood_size < 2) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/D neighbourhood size is ", params.neighbourhood_size,
                                                   ", expected >= 2 (two parents are drawn from it)"));
  }
  if (!std::isfinite(params.pbi_penalty) || params.pbi_penalty < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("MOEA/D PBI penalty theta is ", params.pbi_penalty, ", expected a finite value >= 0"));
  }
  if (!(params.neighbourhood_probability >= 0.0 && params.neighbourhood_probability <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/D neighbourhood probability delta is ",
                                                   params.neighbourhood_probability, ", expected [0, 1]"));
  }
  if (params.max_replacements < 0) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/D maximal replacements nr is ", params.max_replacements,
                                                   ", expected >= 1, or 0 for unlimited"));
  }
  if (absl::Status s = ValidateSbxParams(params.crossover); !s.ok()) return s;
  return ValidateMutationParams(params.mutation);
}

absl::StatusOr<std::unique_ptr<Moead>> Moead::Create(const MoeadParams& params) {
  if (absl::Status s = ValidateMoeadParams(params); !s.ok()) return s;
  absl::StatusOr<Eigen::MatrixXd> weights =
      DecompositionWeights(params.weights, params.setup.population_size, params.setup.num_objectives, "MOEA/D");
  if (!weights.ok()) return weights.status();
  return std::unique_ptr<Moead>(new Moead(params, *std::move(weights)));
}

Moead::Moead(const MoeadParams& params, Eigen::MatrixXd weights)
    : PopulationAlgorithm(params.setup), params_(params), weights_(std::move(weights)) {
  const int size = std::min(params_.neighbourhood_size, static_cast<int>(weights_.rows()));
  neighbourhoods_ = WeightNeighbourhoods(weights_, size);
}

double Moead::Scalarize(const Eigen::VectorXd& objectives, int subproblem) const {
  const Eigen::VectorXd weight = weights_.row(subproblem).transpose();
  if (params_.decomposition == Decomposition::kTchebycheff) return TchebycheffValue(objectives, weight, ideal_);
  return PbiValue(objectives, weight, ideal_, params_.pbi_penalty);
}

std::vector<int> Moead::Pool(int subproblem, bool neighbourhood) const {
  if (neighbourhood) return neighbourhoods_[subproblem];
  std::vector<int> all(static_cast<size_t>(PopulationSize()));
  std::iota(all.begin(), all.end(), 0);
  return all;
}

absl::StatusOr<DecisionMatrix> Moead::OffspringBatch() {
  const int count = PopulationSize();
  const DecisionMatrix& parents = PopulationDecisions();
  DecisionMatrix children(count, parents.cols());
  pending_pool_is_neighbourhood_.assign(static_cast<size_t>(count), 0);
  for (int i = 0; i < count; ++i) {
    const bool neighbourhood = rng().Uniform01() < params_.neighbourhood_probability;
    pending_pool_is_neighbourhood_[i] = neighbourhood ? 1 : 0;
    const std::vector<int> pool = Pool(i, neighbourhood);
    const int size = static_cast<int>(pool.size());
    const int first = rng().UniformInt(size);
    int second = rng().UniformInt(size - 1);
    if (second >= first) ++second;
    absl::StatusOr<Eigen::VectorXd> child =
        MutatedCrossoverChild(parents.row(pool[first]).transpose(), parents.row(pool[second]).transpose(),
                              setup().bounds, params_.crossover, params_.mutation, rng());
    if (!child.ok()) return child.status();
    children.row(i) = child->transpose();
  }
  return children;
}

absl::Status Moead::Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                const Eigen::VectorXd& violations) {
  if (!initialized()) {
    AdoptBatch(candidates, objectives, violations);
    ideal_ = objectives.colwise().minCoeff().transpose();
    return absl::OkStatus();
  }
  for (int i = 0; i < static_cast<int>(candidates.rows()); ++i) {
    const Eigen::VectorXd child = objectives.row(i).transpose();
    ideal_ = ideal_.cwiseMin(child);
    std::vector<int> pool = Pool(i, pending_pool_is_neighbourhood_[i] != 0);
    // With a replacement limit the order decides who is replaced (random, as
    // in MOEA/D-DE); without one every improvable member is, in any order.
    if (params_.max_replacements > 0) rng().Shuffle(pool);
    int replaced = 0;
    for (int j : pool) {
      const bool better =
          violations[i] < PopulationViolations()[j] ||
          (violations[i] == PopulationViolations()[j] &&
           Scalarize(child, j) <= Scalarize(PopulationObjectives().row(j).transpose(), j));
      if (!better) continue;
      ReplaceMember(j, candidates, objectives, violations, i);
      if (params_.max_replacements > 0 && ++replaced >= params_.max_replacements) break;
    }
  }
  pending_pool_is_neighbourhood_.clear();
  return absl::OkStatus();
}

void Moead::SaveExtraState(neuroaction::proto::AlgorithmState& state) const {
  SaveDecompositionState(weights_, ideal_, state);
  PutIntegers(state, "pending_pool_is_neighbourhood", pending_pool_is_neighbourhood_);
}

absl::Status Moead::RestoreExtraState(const neuroaction::proto::AlgorithmState& state) {
  absl::StatusOr<Eigen::VectorXd> ideal =
      RestoreDecompositionState(state, "MOEA/D", weights_, PopulationDecisions().rows(), setup().num_objectives);
  if (!ideal.ok()) return ideal.status();
  absl::StatusOr<std::vector<int>> pools = GetIntegers(state, "pending_pool_is_neighbourhood");
  if (!pools.ok()) return pools.status();
  if (!pools->empty() && static_cast<int>(pools->size()) != PopulationSize()) {
    return absl::InvalidArgumentError(
        absl::StrCat("MOEA/D: saved pending pools list ", pools->size(), " children, expected ", PopulationSize()));
  }
  ideal_ = *std::move(ideal);
  pending_pool_is_neighbourhood_ = *std::move(pools);
  return absl::OkStatus();
}

}  // namespace neuroaction::moea
