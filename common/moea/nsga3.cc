#include "common/moea/nsga3.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/constrained_sort.h"
#include "common/moea/reference_directions.h"
#include "common/moea/state.h"
#include "common/moea/tournament.h"

namespace neuroaction::moea {

absl::Status ValidateNsga3Params(const Nsga3Params& params) {
  if (absl::Status s = ValidateSetup(params.setup); !s.ok()) return s;
  if (absl::Status s = ValidateSbxParams(params.crossover); !s.ok()) return s;
  if (absl::Status s = ValidateMutationParams(params.mutation); !s.ok()) return s;
  if (!(params.asf_zero_threshold >= 0.0) || !std::isfinite(params.asf_zero_threshold)) {
    return absl::InvalidArgumentError(
        absl::StrCat("asf_zero_threshold is ", params.asf_zero_threshold, ", expected a finite value >= 0"));
  }
  const Eigen::MatrixXd& w = params.reference_directions;
  if (w.size() != 0) {
    if (w.cols() != params.setup.num_objectives) {
      return absl::InvalidArgumentError(absl::StrCat("reference directions have ", w.cols(), " columns, expected ",
                                                     params.setup.num_objectives, " (one per objective)"));
    }
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      if (!w.row(i).allFinite() || (w.row(i).array() < 0.0).any() || !(w.row(i).sum() > 0.0)) {
        return absl::InvalidArgumentError(
            absl::StrCat("reference direction ", i, " must be finite, non-negative and not all zero"));
      }
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<Nsga3>> Nsga3::Create(const Nsga3Params& params) {
  if (absl::Status s = ValidateNsga3Params(params); !s.ok()) return s;
  Eigen::MatrixXd directions = params.reference_directions;
  if (directions.size() == 0) {
    absl::StatusOr<Eigen::MatrixXd> generated =
        UniformDirections(params.setup.population_size, params.setup.num_objectives);
    if (!generated.ok()) return generated.status();
    directions = *std::move(generated);
  }
  return std::unique_ptr<Nsga3>(new Nsga3(params, std::move(directions)));
}

Nsga3::Nsga3(const Nsga3Params& params, Eigen::MatrixXd directions)
    : PopulationAlgorithm(params.setup),
      params_(params),
      directions_(std::move(directions)),
      normalization_(params.setup.num_objectives, params.asf_zero_threshold) {}

absl::StatusOr<DecisionMatrix> Nsga3::OffspringBatch() {
  const int n = PopulationSize();
  const Bounds& bounds = setup().bounds;
  const DecisionMatrix& parents = PopulationDecisions();
  const int matings = (n + 1) / 2;
  const std::vector<std::pair<int, int>> entrants = TournamentPairs(n, 2 * matings, rng());
  // Smaller violation wins; between two feasible members (or equal
  // violations) the winner is random, i.e. plain random mating.
  auto winner = [&](std::pair<int, int> pair) {
    const double va = PopulationViolations()[pair.first];
    const double vb = PopulationViolations()[pair.second];
    if ((va > 0.0 || vb > 0.0) && va != vb) return va < vb ? pair.first : pair.second;
    return rng().Uniform01() < 0.5 ? pair.first : pair.second;
  };
  DecisionMatrix children(n, bounds.lower.size());
  int made = 0;
  for (int m = 0; m < matings; ++m) {
    const int first = winner(entrants[2 * m]);
    const int second = winner(entrants[2 * m + 1]);
    if (absl::Status s = AddMutatedCrossoverChildren(parents.row(first).transpose(), parents.row(second).transpose(),
                                                     bounds, params_.crossover, params_.mutation, rng(), children, &made);
        !s.ok()) {
      return s;
    }
  }
  return children;
}

std::vector<int> Nsga3::Niching(int count, const std::vector<int>& last_front, std::vector<int>& niche_count,
                                const NicheAssociation& association) {
  std::vector<int> chosen;
  std::vector<bool> available(last_front.size(), true);
  while (static_cast<int>(chosen.size()) < count) {
    // Niches that still have candidates, ascending, and the smallest count among them.
    std::vector<int> open;
    for (size_t i = 0; i < last_front.size(); ++i) {
      if (available[i]) open.push_back(association.niche[static_cast<size_t>(last_front[i])]);
    }
    std::sort(open.begin(), open.end());
    open.erase(std::unique(open.begin(), open.end()), open.end());
    int fewest = niche_count[static_cast<size_t>(open.front())];
    for (int j : open) fewest = std::min(fewest, niche_count[static_cast<size_t>(j)]);
    std::vector<int> emptiest;
    for (int j : open) {
      if (niche_count[static_cast<size_t>(j)] == fewest) emptiest.push_back(j);
    }
    rng().Shuffle(emptiest);
    const size_t wanted = static_cast<size_t>(count) - chosen.size();
    if (emptiest.size() > wanted) emptiest.resize(wanted);
    for (int j : emptiest) {
      std::vector<size_t> members;
      for (size_t i = 0; i < last_front.size(); ++i) {
        if (available[i] && association.niche[static_cast<size_t>(last_front[i])] == j) members.push_back(i);
      }
      rng().Shuffle(members);
      size_t pick = members.front();
      if (niche_count[static_cast<size_t>(j)] == 0) {
        // Nearest to the line; the shuffle breaks exact ties at random.
        for (size_t i : members) {
          if (association.distance[last_front[i]] < association.distance[last_front[pick]]) pick = i;
        }
      }
      available[pick] = false;
      chosen.push_back(last_front[pick]);
      ++niche_count[static_cast<size_t>(j)];
    }
  }
  return chosen;
}

absl::Status Nsga3::Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                const Eigen::VectorXd& violations) {
  const int n = PopulationSize();
  const SelectionPool pool = PoolWithPopulation(candidates, objectives, violations);
  const ObjectiveMatrix& merged_f = pool.objectives;
  const Eigen::VectorXd& merged_v = pool.violations;

  absl::StatusOr<std::vector<std::vector<int>>> fronts = ConstrainedNonDominatedSort(merged_f, merged_v);
  if (!fronts.ok()) return fronts.status();

  // Normalisation sees the feasible candidates only (all of them when none is feasible).
  std::vector<int> feasible;
  for (Eigen::Index i = 0; i < merged_v.size(); ++i) {
    if (merged_v[i] <= 0.0) feasible.push_back(static_cast<int>(i));
  }
  const bool any_feasible = !feasible.empty();
  ObjectiveMatrix reference_f = merged_f;
  std::vector<int> first_front = fronts->front();
  if (any_feasible && feasible.size() < static_cast<size_t>(merged_f.rows())) {
    reference_f.resize(static_cast<Eigen::Index>(feasible.size()), merged_f.cols());
    std::vector<int> local(static_cast<size_t>(merged_f.rows()), -1);
    for (size_t i = 0; i < feasible.size(); ++i) {
      reference_f.row(static_cast<Eigen::Index>(i)) = merged_f.row(feasible[i]);
      local[static_cast<size_t>(feasible[i])] = static_cast<int>(i);
    }
    for (int& i : first_front) i = local[static_cast<size_t>(i)];  // the first front is feasible here
  }
  normalization_.Update(reference_f, first_front);

  // S_t: whole fronts until at least N.
  std::vector<int> kept;
  size_t last = 0;
  for (; last < fronts->size(); ++last) {
    if (static_cast<int>(kept.size() + (*fronts)[last].size()) >= n) break;
    kept.insert(kept.end(), (*fronts)[last].begin(), (*fronts)[last].end());
  }
  std::vector<int> survivors = kept;
  if (last < fronts->size()) {
    const std::vector<int>& last_front = (*fronts)[last];
    const int remaining = n - static_cast<int>(kept.size());
    if (static_cast<int>(last_front.size()) == remaining) {
      survivors.insert(survivors.end(), last_front.begin(), last_front.end());
    } else {
      const NicheAssociation association = AssociateWithReferenceLines(
          merged_f, directions_, normalization_.IdealPoint(), normalization_.NadirPoint());
      std::vector<int> niche_count(static_cast<size_t>(directions_.rows()), 0);
      for (int i : kept) ++niche_count[static_cast<size_t>(association.niche[static_cast<size_t>(i)])];
      const std::vector<int> chosen = Niching(remaining, last_front, niche_count, association);
      survivors.insert(survivors.end(), chosen.begin(), chosen.end());
    }
  }

  KeepSurvivors(pool, survivors);
  return absl::OkStatus();
}

void Nsga3::SaveExtraState(neuroaction::proto::AlgorithmState& state) const {
  PutMatrix(state, "reference_directions", directions_);
  PutVector(state, "ideal", normalization_.IdealPoint());
  PutVector(state, "worst", normalization_.WorstPoint());
  PutVector(state, "nadir", normalization_.NadirPoint());
  PutMatrix(state, "extremes", normalization_.ExtremePoints());
}

absl::Status Nsga3::RestoreExtraState(const neuroaction::proto::AlgorithmState& state) {
  absl::StatusOr<Eigen::MatrixXd> directions = GetMatrix(state, "reference_directions");
  absl::StatusOr<Eigen::VectorXd> ideal = GetVector(state, "ideal");
  absl::StatusOr<Eigen::VectorXd> worst = GetVector(state, "worst");
  absl::StatusOr<Eigen::VectorXd> nadir = GetVector(state, "nadir");
  absl::StatusOr<Eigen::MatrixXd> extremes = GetMatrix(state, "extremes");
  for (const absl::Status& s :
       {directions.status(), ideal.status(), worst.status(), nadir.status(), extremes.status()}) {
    if (!s.ok()) return s;
  }
  if (*directions != directions_) {
    return absl::InvalidArgumentError(absl::StrCat("nsga3 state uses ", directions->rows(),
                                                   " different reference directions than this instance's ",
                                                   directions_.rows()));
  }
  const Eigen::Index members = PopulationDecisions().rows();
  if (members != 0 && members != PopulationSize()) {
    return absl::InvalidArgumentError(absl::StrCat("nsga3 state holds a population of ", members,
                                                   ", this instance has population size ", PopulationSize()));
  }
  return normalization_.Restore(*ideal, *worst, *extremes, *nadir);
}

}  // namespace neuroaction::moea
