#include "common/moea/moeadd.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/metrics/pareto.h"
#include "common/moea/moead_decomposition.h"
#include "common/moea/state.h"

namespace neuroaction::moea {
namespace {

// Everything the removal rules look at, for one population plus newcomer.
struct UpdateView {
  std::vector<int> regions;
  std::vector<int> level;        // non-domination level, 0 = first
  std::vector<double> pbi;       // g of each solution for its own subregion
  std::vector<int> niche_count;  // per subregion
  std::vector<double> pbi_sum;   // per subregion
};

// Most crowded subregion among `candidates` (subregion indices); ties:
// largest sum of g, then lowest index.
int MostCrowded(const UpdateView& view, const std::vector<int>& candidates) {
  int best = -1;
  for (int region : candidates) {
    if (best < 0) {
      best = region;
      continue;
    }
    const int count = view.niche_count[region];
    const int best_count = view.niche_count[best];
    if (count > best_count || (count == best_count && view.pbi_sum[region] > view.pbi_sum[best]) ||
        (count == best_count && view.pbi_sum[region] == view.pbi_sum[best] && region < best)) {
      best = region;
    }
  }
  return best;
}

// Largest g among `members` (solution indices); ties: lowest index.
int LargestPbi(const UpdateView& view, const std::vector<int>& members) {
  int worst = members.front();
  for (int x : members) {
    if (view.pbi[x] > view.pbi[worst] || (view.pbi[x] == view.pbi[worst] && x < worst)) worst = x;
  }
  return worst;
}

int LocateWorst(const UpdateView& view) {
  std::vector<int> all_regions(view.niche_count.size());
  std::iota(all_regions.begin(), all_regions.end(), 0);
  const int crowded = MostCrowded(view, all_regions);
  int worst_level = -1;
  for (size_t x = 0; x < view.regions.size(); ++x) {
    if (view.regions[x] == crowded) worst_level = std::max(worst_level, view.level[x]);
  }
  std::vector<int> members;
  for (size_t x = 0; x < view.regions.size(); ++x) {
    if (view.regions[x] == crowded && view.level[x] == worst_level) members.push_back(static_cast<int>(x));
  }
  return LargestPbi(view, members);
}

// PlatEMO's constrained removal: most violating first, preferring one whose
// subregion holds other solutions.
int ConstrainedRemoval(const UpdateView& view, const Eigen::VectorXd& violations) {
  std::vector<int> infeasible;
  for (int x = 0; x < static_cast<int>(violations.size()); ++x) {
    if (violations[x] > 0.0) infeasible.push_back(x);
  }
  std::stable_sort(infeasible.begin(), infeasible.end(), [&](int a, int b) { return violations[a] > violations[b]; });
  for (int x : infeasible) {
    if (view.niche_count[view.regions[x]] > 1) return x;
  }
  return infeasible.front();
}

}  // namespace

absl::Status ValidateMoeaddParams(const MoeaddParams& params) {
  if (absl::Status s = ValidateSetup(params.setup); !s.ok()) return s;
  if (params.neighbourhood_size < 2) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/DD neighbourhood size is ", params.neighbourhood_size,
                                                   ", expected >= 2 (parents come from two subregions of it)"));
  }
  if (!(params.neighbourhood_probability >= 0.0 && params.neighbourhood_probability <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/DD neighbourhood probability delta is ",
                                                   params.neighbourhood_probability, ", expected [0, 1]"));
  }
  if (!std::isfinite(params.pbi_penalty) || params.pbi_penalty < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("MOEA/DD PBI penalty theta is ", params.pbi_penalty, ", expected a finite value >= 0"));
  }
  if (params.children_per_mating != 1 && params.children_per_mating != 2) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/DD children per mating is ", params.children_per_mating,
                                                   ", expected 1 or 2 (SBX makes two children)"));
  }
  if (absl::Status s = ValidateSbxParams(params.crossover); !s.ok()) return s;
  return ValidateMutationParams(params.mutation);
}

absl::StatusOr<int> MoeaddRemovalIndex(const Eigen::MatrixXd& objectives, const std::vector<int>& regions,
                                       const Eigen::VectorXd& violations, const Eigen::MatrixXd& weights,
                                       const Eigen::VectorXd& ideal, double pbi_penalty) {
  const int count = static_cast<int>(objectives.rows());
  if (count < 2 || static_cast<int>(regions.size()) != count ||
      (violations.size() != 0 && violations.size() != count) || ideal.size() != objectives.cols() ||
      weights.cols() != objectives.cols()) {
    return absl::InvalidArgumentError(
        absl::StrCat("MOEA/DD removal needs >= 2 solutions with one subregion each and matching sizes; got ", count,
                     " x ", objectives.cols(), " objectives, ", regions.size(), " subregions, ", violations.size(),
                     " violations, ideal point of ", ideal.size(), ", weights with ", weights.cols(), " columns"));
  }
  UpdateView view;
  view.regions = regions;
  view.niche_count.assign(static_cast<size_t>(weights.rows()), 0);
  view.pbi_sum.assign(static_cast<size_t>(weights.rows()), 0.0);
  view.pbi.resize(static_cast<size_t>(count));
  for (int x = 0; x < count; ++x) {
    const int region = regions[x];
    if (region < 0 || region >= weights.rows()) {
      return absl::InvalidArgumentError(
          absl::StrCat("MOEA/DD solution ", x, " has subregion ", region, ", expected [0, ", weights.rows(), ")"));
    }
    view.pbi[x] = PbiValue(objectives.row(x).transpose(), weights.row(region).transpose(), ideal, pbi_penalty);
    ++view.niche_count[region];
    view.pbi_sum[region] += view.pbi[x];
  }
  if (violations.size() != 0 && violations.maxCoeff() > 0.0) return ConstrainedRemoval(view, violations);

  absl::StatusOr<std::vector<std::vector<int>>> fronts = metrics::NonDominatedSort(objectives);
  if (!fronts.ok()) return fronts.status();
  view.level.assign(static_cast<size_t>(count), 0);
  for (size_t f = 0; f < fronts->size(); ++f) {
    for (int x : (*fronts)[f]) view.level[x] = static_cast<int>(f);
  }
  if (fronts->size() == 1) return LocateWorst(view);
  const std::vector<int>& last = fronts->back();
  if (last.size() == 1) {
    const int x = last.front();
    return view.niche_count[regions[x]] > 1 ? x : LocateWorst(view);
  }
  std::vector<int> last_regions;
  for (int x : last) last_regions.push_back(regions[x]);
  const int crowded = MostCrowded(view, last_regions);
  if (view.niche_count[crowded] <= 1) return LocateWorst(view);
  std::vector<int> members;
  for (int x : last) {
    if (regions[x] == crowded) members.push_back(x);
  }
  return LargestPbi(view, members);
}

absl::StatusOr<std::unique_ptr<Moeadd>> Moeadd::Create(const MoeaddParams& params) {
  if (absl::Status s = ValidateMoeaddParams(params); !s.ok()) return s;
  absl::StatusOr<Eigen::MatrixXd> weights =
      DecompositionWeights(params.weights, params.setup.population_size, params.setup.num_objectives, "MOEA/DD");
  if (!weights.ok()) return weights.status();
  return std::unique_ptr<Moeadd>(new Moeadd(params, *std::move(weights)));
}

Moeadd::Moeadd(const MoeaddParams& params, Eigen::MatrixXd weights)
    : PopulationAlgorithm(params.setup), params_(params), weights_(std::move(weights)) {
  const int size = std::min(params_.neighbourhood_size, static_cast<int>(weights_.rows()));
  neighbourhoods_ = WeightNeighbourhoods(weights_, size);
}

int Moeadd::Associate(const Eigen::VectorXd& objectives) const {
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int j = 0; j < static_cast<int>(weights_.rows()); ++j) {
    const double distance = PerpendicularDistance(objectives, weights_.row(j).transpose(), ideal_);
    if (distance < best_distance) {
      best_distance = distance;
      best = j;
    }
  }
  return best;
}

absl::StatusOr<DecisionMatrix> Moeadd::OffspringBatch() {
  const int count = PopulationSize();
  std::vector<std::vector<int>> members(static_cast<size_t>(weights_.rows()));
  for (int x = 0; x < static_cast<int>(regions_.size()); ++x) members[regions_[x]].push_back(x);
  std::vector<int> occupied;
  for (int j = 0; j < static_cast<int>(members.size()); ++j) {
    if (!members[j].empty()) occupied.push_back(j);
  }
  const int per_mating = params_.children_per_mating;
  DecisionMatrix children(count * per_mating, PopulationDecisions().cols());
  for (int i = 0; i < count; ++i) {
    std::vector<int> candidates;
    if (rng().Uniform01() < params_.neighbourhood_probability) {
      for (int j : neighbourhoods_[i]) {
        if (!members[j].empty()) candidates.push_back(j);
      }
    }
    if (candidates.size() < 2) candidates = occupied;
    int first_parent;
    int second_parent;
    const int regions = static_cast<int>(candidates.size());
    if (regions >= 2) {
      const int a = rng().UniformInt(regions);
      int b = rng().UniformInt(regions - 1);
      if (b >= a) ++b;
      const std::vector<int>& first_members = members[candidates[a]];
      const std::vector<int>& second_members = members[candidates[b]];
      first_parent = first_members[rng().UniformInt(static_cast<int>(first_members.size()))];
      second_parent = second_members[rng().UniformInt(static_cast<int>(second_members.size()))];
    } else {
      // The whole population sits in one subregion: any two members.
      first_parent = rng().UniformInt(count);
      second_parent = rng().UniformInt(count - 1);
      if (second_parent >= first_parent) ++second_parent;
    }
    const Eigen::VectorXd first = PopulationDecisions().row(first_parent).transpose();
    const Eigen::VectorXd second = PopulationDecisions().row(second_parent).transpose();
    if (per_mating == 2) {
      int next_row = 2 * i;
      if (absl::Status s = AddMutatedCrossoverChildren(first, second, setup().bounds, params_.crossover,
                                                       params_.mutation, rng(), children, &next_row);
          !s.ok()) {
        return s;
      }
      continue;
    }
    absl::StatusOr<Eigen::VectorXd> child =
        MutatedCrossoverChild(first, second, setup().bounds, params_.crossover, params_.mutation, rng());
    if (!child.ok()) return child.status();
    children.row(i) = child->transpose();
  }
  return children;
}

absl::Status Moeadd::Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                 const Eigen::VectorXd& violations) {
  if (!initialized()) {
    AdoptBatch(candidates, objectives, violations);
    ideal_ = objectives.colwise().minCoeff().transpose();
    regions_.resize(static_cast<size_t>(objectives.rows()));
    for (int x = 0; x < static_cast<int>(objectives.rows()); ++x)
      regions_[x] = Associate(objectives.row(x).transpose());
    return absl::OkStatus();
  }
  const int size = static_cast<int>(PopulationObjectives().rows());
  Eigen::MatrixXd extended(size + 1, PopulationObjectives().cols());
  extended.topRows(size) = PopulationObjectives();
  Eigen::VectorXd extended_violations(size + 1);
  extended_violations.head(size) = PopulationViolations();
  std::vector<int> extended_regions = regions_;
  extended_regions.push_back(0);
  const int per_mating = params_.children_per_mating;
  for (int c = 0; c < static_cast<int>(candidates.rows()); ++c) {
    // As in MOEADD.java, z* takes in both children of a mating before the
    // first of them is associated and used to update the population.
    if (c % per_mating == 0) {
      const int siblings = std::min(per_mating, static_cast<int>(candidates.rows()) - c);
      ideal_ = ideal_.cwiseMin(objectives.middleRows(c, siblings).colwise().minCoeff().transpose());
    }
    const Eigen::VectorXd child = objectives.row(c).transpose();
    const int region = Associate(child);
    extended.row(size) = objectives.row(c);
    extended_violations[size] = violations[c];
    extended_regions[size] = region;
    absl::StatusOr<int> removed =
        MoeaddRemovalIndex(extended, extended_regions, extended_violations, weights_, ideal_, params_.pbi_penalty);
    if (!removed.ok()) return removed.status();
    if (*removed == size) continue;  // the child itself is the worst
    const int x = *removed;
    ReplaceMember(x, candidates, objectives, violations, c);
    regions_[x] = region;
    extended.row(x) = objectives.row(c);
    extended_violations[x] = violations[c];
    extended_regions[x] = region;
  }
  return absl::OkStatus();
}

void Moeadd::ObjectivesRevised() {
  for (int x = 0; x < static_cast<int>(PopulationObjectives().rows()); ++x) {
    regions_[static_cast<size_t>(x)] = Associate(PopulationObjectives().row(x).transpose());
  }
}

void Moeadd::SaveExtraState(neuroaction::proto::AlgorithmState& state) const {
  SaveDecompositionState(weights_, ideal_, state);
  PutIntegers(state, "subregions", regions_);
}

absl::Status Moeadd::RestoreExtraState(const neuroaction::proto::AlgorithmState& state) {
  absl::StatusOr<Eigen::VectorXd> ideal =
      RestoreDecompositionState(state, "MOEA/DD", weights_, PopulationDecisions().rows(), setup().num_objectives);
  if (!ideal.ok()) return ideal.status();
  absl::StatusOr<std::vector<int>> regions = GetIntegers(state, "subregions");
  if (!regions.ok()) return regions.status();
  if (static_cast<Eigen::Index>(regions->size()) != PopulationDecisions().rows()) {
    return absl::InvalidArgumentError(absl::StrCat("MOEA/DD: saved state has ", regions->size(),
                                                   " subregion entries for ", PopulationDecisions().rows(),
                                                   " members"));
  }
  for (int region : *regions) {
    if (region < 0 || region >= weights_.rows()) {
      return absl::InvalidArgumentError(
          absl::StrCat("MOEA/DD: saved subregion ", region, " is outside [0, ", weights_.rows(), ")"));
    }
  }
  ideal_ = *std::move(ideal);
  regions_ = *std::move(regions);
  return absl::OkStatus();
}

}  // namespace neuroaction::moea
