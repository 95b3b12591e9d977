#include "common/moea/hype.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/constrained_sort.h"
#include "common/moea/state.h"

namespace neuroaction::moea {

absl::Status ValidateHypeParams(const HypeParams& params) {
  if (absl::Status s = ValidateSetup(params.setup); !s.ok()) return s;
  if (params.fitness.samples < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("HypE sample count is ", params.fitness.samples, ", expected at least 1"));
  }
  if (params.reference_point.size() != 0) {
    if (params.reference_point.size() != params.setup.num_objectives) {
      return absl::InvalidArgumentError(absl::StrCat("HypE reference point has ", params.reference_point.size(),
                                                     " coordinates, expected ", params.setup.num_objectives));
    }
    for (Eigen::Index k = 0; k < params.reference_point.size(); ++k) {
      if (!std::isfinite(params.reference_point[k])) {
        return absl::InvalidArgumentError(absl::StrCat("HypE reference point coordinate ", k, " is ",
                                                       params.reference_point[k], ", expected a finite value"));
      }
    }
  }
  if (params.reference_margin.has_value() && (!std::isfinite(*params.reference_margin) || *params.reference_margin <= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("HypE reference margin is ", *params.reference_margin, ", expected a finite value > 0"));
  }
  if (absl::Status s = ValidateSbxParams(params.crossover); !s.ok()) return s;
  return ValidateMutationParams(params.mutation);
}

double DefaultReferenceMargin(int num_objectives) { return num_objectives <= 2 ? 1.0 : 0.2; }

absl::StatusOr<std::unique_ptr<Hype>> Hype::Create(const HypeParams& params) {
  if (absl::Status s = ValidateHypeParams(params); !s.ok()) return s;
  return std::unique_ptr<Hype>(new Hype(params));
}

Hype::Hype(const HypeParams& params)
    : PopulationAlgorithm(params.setup), params_(params), reference_(params.reference_point) {}

Eigen::VectorXd Hype::MarginReference(const ObjectiveMatrix& objectives) const {
  const Eigen::VectorXd nadir = objectives.colwise().maxCoeff().transpose();
  const Eigen::VectorXd ideal = objectives.colwise().minCoeff().transpose();
  Eigen::VectorXd range = nadir - ideal;
  for (Eigen::Index k = 0; k < range.size(); ++k) {
    if (!(range[k] > 0.0)) range[k] = 1.0;
  }
  return nadir + params_.reference_margin.value_or(DefaultReferenceMargin(setup().num_objectives)) * range;
}

bool Hype::AdaptiveReference() const {
  return params_.reference_point.size() == 0 && params_.reference_rule == HypeReferenceRule::kAdaptive;
}

absl::StatusOr<DecisionMatrix> Hype::OffspringBatch() {
  const int count = PopulationSize();
  const DecisionMatrix& parents = PopulationDecisions();
  const Eigen::VectorXd& parent_violations = PopulationViolations();
  if (AdaptiveReference()) reference_ = MarginReference(PopulationObjectives());
  absl::StatusOr<std::vector<double>> fitness =
      HypeFitness(PopulationObjectives(), reference_, count, params_.fitness, rng());
  if (!fitness.ok()) return fitness.status();
  const int pairs = (count + 1) / 2;
  std::vector<int> pool(static_cast<size_t>(2 * pairs));
  for (int& winner : pool) {
    const int a = rng().UniformInt(count);
    const int b = rng().UniformInt(count);
    const bool a_wins =
        parent_violations[a] < parent_violations[b] ||
        (parent_violations[a] == parent_violations[b] && (*fitness)[a] >= (*fitness)[b]);
    winner = a_wins ? a : b;
  }
  DecisionMatrix children(count, parents.cols());
  int next_row = 0;
  for (int p = 0; p < pairs; ++p) {
    if (absl::Status s = AddMutatedCrossoverChildren(parents.row(pool[2 * p]).transpose(),
                                                     parents.row(pool[2 * p + 1]).transpose(), setup().bounds,
                                                     params_.crossover, params_.mutation, rng(), children, &next_row);
        !s.ok()) {
      return s;
    }
  }
  return children;
}

absl::Status Hype::Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                               const Eigen::VectorXd& violations) {
  if (!initialized()) {
    AdoptBatch(candidates, objectives, violations);
    if (params_.reference_point.size() == 0) reference_ = MarginReference(objectives);
    return absl::OkStatus();
  }
  const int count = PopulationSize();
  const SelectionPool pool = PoolWithPopulation(candidates, objectives, violations);
  const ObjectiveMatrix& merged_objectives = pool.objectives;

  absl::StatusOr<std::vector<std::vector<int>>> fronts =
      ConstrainedNonDominatedSort(merged_objectives, pool.violations);
  if (!fronts.ok()) return fronts.status();
  if (AdaptiveReference()) {
    // From the fronts that can survive, so that far-off dominated offspring
    // (DTLZ1/3 make many) do not push the reference point away.
    std::vector<int> contenders;
    for (const std::vector<int>& front : *fronts) {
      if (static_cast<int>(contenders.size()) >= count) break;
      contenders.insert(contenders.end(), front.begin(), front.end());
    }
    ObjectiveMatrix contender_objectives(static_cast<Eigen::Index>(contenders.size()), merged_objectives.cols());
    for (size_t i = 0; i < contenders.size(); ++i) {
      contender_objectives.row(static_cast<Eigen::Index>(i)) = merged_objectives.row(contenders[i]);
    }
    reference_ = MarginReference(contender_objectives);
  }
  std::vector<int> next;
  for (const std::vector<int>& front : *fronts) {
    const int free_slots = count - static_cast<int>(next.size());
    if (free_slots <= 0) break;
    if (static_cast<int>(front.size()) <= free_slots) {
      next.insert(next.end(), front.begin(), front.end());
      continue;
    }
    Eigen::MatrixXd front_objectives(static_cast<Eigen::Index>(front.size()), merged_objectives.cols());
    for (size_t i = 0; i < front.size(); ++i) {
      front_objectives.row(static_cast<Eigen::Index>(i)) = merged_objectives.row(front[i]);
    }
    absl::StatusOr<std::vector<int>> kept =
        HypeGreedyReduce(front_objectives, reference_, free_slots, params_.fitness, rng());
    if (!kept.ok()) return kept.status();
    for (int local : *kept) next.push_back(front[local]);
    break;
  }
  KeepSurvivors(pool, next);
  return absl::OkStatus();
}

void Hype::SaveExtraState(neuroaction::proto::AlgorithmState& state) const {
  PutVector(state, "reference_point", reference_);
}

absl::Status Hype::RestoreExtraState(const neuroaction::proto::AlgorithmState& state) {
  absl::StatusOr<Eigen::VectorXd> reference = GetVector(state, "reference_point");
  if (!reference.ok()) return reference.status();
  if (reference->size() != 0 && reference->size() != setup().num_objectives) {
    return absl::InvalidArgumentError(absl::StrCat("HypE: saved reference point has ", reference->size(),
                                                   " coordinates, expected ", setup().num_objectives));
  }
  const Eigen::Index members = PopulationDecisions().rows();
  if (members != 0 && members != PopulationSize()) {
    return absl::InvalidArgumentError(
        absl::StrCat("HypE: saved population has ", members, " members, expected ", PopulationSize()));
  }
  reference_ = *std::move(reference);
  return absl::OkStatus();
}

}  // namespace neuroaction::moea
