#include "common/moea/nsga2.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/moea/constrained_sort.h"
#include "common/moea/crowding_distance.h"
#include "common/moea/state.h"
#include "common/moea/tournament.h"

namespace neuroaction::moea {

absl::Status ValidateNsga2Params(const Nsga2Params& params) {
  if (absl::Status s = ValidateSetup(params.setup); !s.ok()) return s;
  if (absl::Status s = ValidateSbxParams(params.crossover); !s.ok()) return s;
  return ValidateMutationParams(params.mutation);
}

absl::StatusOr<std::unique_ptr<Nsga2>> Nsga2::Create(const Nsga2Params& params) {
  if (absl::Status s = ValidateNsga2Params(params); !s.ok()) return s;
  return std::unique_ptr<Nsga2>(new Nsga2(params));
}

int Nsga2::Tournament(int a, int b) {
  if (ranks_[a] != ranks_[b]) return ranks_[a] < ranks_[b] ? a : b;
  if (crowding_[a] != crowding_[b]) return crowding_[a] > crowding_[b] ? a : b;
  return rng().Uniform01() <= 0.5 ? a : b;
}

absl::StatusOr<DecisionMatrix> Nsga2::OffspringBatch() {
  const int n = PopulationSize();
  const Bounds& bounds = setup().bounds;
  const DecisionMatrix& parents = PopulationDecisions();
  const int matings = (n + 1) / 2;
  const std::vector<std::pair<int, int>> entrants = TournamentPairs(n, 2 * matings, rng());
  DecisionMatrix children(n, bounds.lower.size());
  int made = 0;
  for (int m = 0; m < matings; ++m) {
    const int first = Tournament(entrants[2 * m].first, entrants[2 * m].second);
    const int second = Tournament(entrants[2 * m + 1].first, entrants[2 * m + 1].second);
    if (absl::Status s = AddMutatedCrossoverChildren(parents.row(first).transpose(), parents.row(second).transpose(),
                                                     bounds, params_.crossover, params_.mutation, rng(), children, &made);
        !s.ok()) {
      return s;
    }
  }
  return children;
}

absl::Status Nsga2::Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                                const Eigen::VectorXd& violations) {
  const int n = PopulationSize();
  const SelectionPool pool = PoolWithPopulation(candidates, objectives, violations);
  const ObjectiveMatrix& merged_f = pool.objectives;

  absl::StatusOr<std::vector<std::vector<int>>> fronts = ConstrainedNonDominatedSort(merged_f, pool.violations);
  if (!fronts.ok()) return fronts.status();
  std::vector<int> survivors;
  std::vector<int> ranks;
  std::vector<double> crowding;
  survivors.reserve(static_cast<size_t>(n));
  for (size_t f = 0; f < fronts->size() && static_cast<int>(survivors.size()) < n; ++f) {
    const std::vector<int>& front = (*fronts)[f];
    const Eigen::VectorXd distance = CrowdingDistance(merged_f, front);
    std::vector<int> order(front.size());
    std::iota(order.begin(), order.end(), 0);
    const size_t room = static_cast<size_t>(n) - survivors.size();
    if (front.size() > room) {
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return distance[a] > distance[b]; });
      order.resize(room);
    }
    for (int i : order) {
      survivors.push_back(front[static_cast<size_t>(i)]);
      ranks.push_back(static_cast<int>(f));
      crowding.push_back(distance[i]);
    }
  }
  KeepSurvivors(pool, survivors);
  crowding_ = Eigen::Map<const Eigen::VectorXd>(crowding.data(), static_cast<Eigen::Index>(crowding.size()));
  ranks_ = std::move(ranks);
  return absl::OkStatus();
}

void Nsga2::SaveExtraState(neuroaction::proto::AlgorithmState& state) const {
  PutIntegers(state, "ranks", ranks_);
  PutVector(state, "crowding", crowding_);
}

absl::Status Nsga2::RestoreExtraState(const neuroaction::proto::AlgorithmState& state) {
  absl::StatusOr<std::vector<int>> ranks = GetIntegers(state, "ranks");
  if (!ranks.ok()) return ranks.status();
  absl::StatusOr<Eigen::VectorXd> crowding = GetVector(state, "crowding");
  if (!crowding.ok()) return crowding.status();
  const Eigen::Index members = PopulationDecisions().rows();
  if (static_cast<Eigen::Index>(ranks->size()) != members || crowding->size() != members) {
    return absl::InvalidArgumentError(absl::StrCat("nsga2 state holds ", ranks->size(), " ranks and ",
                                                   crowding->size(), " crowding distances for a population of ",
                                                   members));
  }
  if (members != 0 && members != PopulationSize()) {
    return absl::InvalidArgumentError(absl::StrCat("nsga2 state holds a population of ", members,
                                                   ", this instance has population size ", PopulationSize()));
  }
  ranks_ = *std::move(ranks);
  crowding_ = *std::move(crowding);
  return absl::OkStatus();
}

}  // namespace neuroaction::moea
