// MOEA/DD: K. Li, K. Deb, Q. Zhang and S. Kwong, "An evolutionary
// many-objective optimization algorithm based on dominance and
// decomposition", IEEE TEVC 19(5):694-716, 2015.
//
// Each weight vector w_j spans a subregion: a solution belongs to the
// subregion whose reference line (through the ideal point z* along w_j) is
// nearest in perpendicular distance, fixed when the solution enters the
// population (Sec. III-A, Ke Li's reference code). The niche count of a
// subregion is the number of its solutions (localized density).
//
// Mating (Sec. III-C): with probability delta the two parents come from two
// distinct non-empty subregions among the T nearest of subproblem i (fewer
// than two: from the whole population), otherwise from two distinct
// non-empty subregions of the whole population; one random solution of each
// (as in the authors' code). SBX (eta_c = 30, probability 1), then
// polynomial mutation (eta_m = 20, probability 1/D) of each child kept, as
// in the paper's experiments (and jMetal's MOEADDRunner).
//
// Update (Sec. III-D, Algorithm 3) for each child x^c, with S = P + {x^c},
// its non-domination levels F_1..F_l recomputed and g the PBI value
// (theta = 5) of a solution for its own subregion's weight:
//  - l = 1: remove LOCATE_WORST(S).
//  - |F_l| = 1: remove that solution unless it is alone in its subregion,
//    in which case remove LOCATE_WORST(S) (the isolated solution is kept
//    for diversity although it is the worst ranked).
//  - otherwise: among the subregions of F_l's solutions take the most
//    crowded (ties: largest sum of g over the subregion); if it holds more
//    than one solution, remove the F_l solution in it with the largest g,
//    else (every F_l solution is isolated) remove LOCATE_WORST(S).
// LOCATE_WORST(S) (Algorithm 4): in the most crowded subregion of S (ties:
// largest sum of g), among its solutions of the worst level, the largest g.
// Remaining ties go to the lower index (subregion, then solution).
//
// Batch form as in moead.h: Ask makes children_per_mating children for
// each subproblem i from the current population (rows k*i .. k*i+k-1); Tell
// applies the update child by child in that order, after z* has taken in
// every child of the same mating.
//
// Children per mating. Ke Li's released code (JerryI00/releasing-codes-java,
// src/jmetal/metaheuristics/moead/MOEADD.java, execute()) evaluates BOTH SBX
// children of every mating (`evaluations_ += 2`), updates z* with both, then
// calls updateArchive on child 0 and then child 1; it stops on an evaluation
// budget and its `gen` counter is one sweep over the N subproblems (2N
// evaluations). PlatEMO's MOEADD.m (OperatorGAhalf) and jMetal 5's port
// keep one child. The paper (Li et al. 2015) gives budgets in generations.
// Default 1, although the authors' code makes 2, because the published
// tables fit a budget of N evaluations per published generation (our
// inference; the paper's text was not at hand), which is what one child
// per mating gives: with 2 children at the published
// generation counts (2N per generation) our DTLZ1 / DTLZ2 medians (1.2e-4 /
// 1.8e-4, 20 seeds) are 4-5 times better than the published 5.8e-4 / 8.1e-4,
// while with 2 children at half the generations (same evaluations) they are
// 5.0e-4 / 9.0e-4, like the paper (one child: 8.7e-4 / 7.5e-4). Keeping N
// candidates per Ask also keeps callers that plan a budget as generations
// times PopulationSize() (the coordinator's generation loop) honest. Use 2,
// with half the generations, to follow the authors' code evaluation for
// evaluation (up to the differences below).
//
// Known remaining differences from MOEADD.java, not adopted: it is
// steady-state (each mating sees the population left by the previous
// child) in a random permutation of subproblems; its update scalarizes with
// "Norm_ITCH", max_i ((f_i - z_i) / (nadir_i - z_i)) / w_i (w scaled to unit
// length in place by calculateDistance2, nadir the running maximum of all
// evaluated points) where PlatEMO (CalPBI.m), jMetal's MOEADDRunner and, as
// recalled, the paper use PBI (theta = 5); when all of S is non-dominated it replaces the worst of
// the most crowded subregion only if the child is better there, with a coin
// flip between the child's and the most crowded subregion on a count tie
// (deleteRankOne) instead of LOCATE_WORST; and the initial solution i is put
// in subregion i rather than its nearest.
//
// Constraint violations, when given and any is positive in S, take over the
// removal (PlatEMO's MOEA/DD): the most violating solution whose subregion
// holds others is removed, or the most violating one if all are isolated.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/moea/algorithm.h"
#include "common/moea/population_algorithm.h"
#include "common/moea/variation.h"

namespace neuroaction::moea {

struct MoeaddParams {
  // population_size is the requested number of weight vectors (UniformDirections).
  AlgorithmSetup setup;
  // Explicit weight vectors (rows, non-negative, not all zero); empty = generated.
  Eigen::MatrixXd weights;
  // T (20 in the paper); capped at the number of weights.
  int neighbourhood_size = 20;
  // delta, probability of mating within the neighbourhood (0.9 in the paper).
  double neighbourhood_probability = 0.9;
  // theta of the PBI function used by the update (5 in the paper).
  double pbi_penalty = 5.0;
  // Children evaluated per mating, 1 or 2 (see "Children per mating" above).
  int children_per_mating = 1;
  SbxParams crossover = {.distribution_index = 30.0, .probability = 1.0};
  PolynomialMutationParams mutation;
};

absl::Status ValidateMoeaddParams(const MoeaddParams& params);

// The update's choice (rules above): the row of `objectives` to remove from
// a population plus one newcomer. regions[i] is row i's subregion (a row of
// `weights`), violations is empty or one value per row, `ideal` is z*.
absl::StatusOr<int> MoeaddRemovalIndex(const Eigen::MatrixXd& objectives, const std::vector<int>& regions,
                                       const Eigen::VectorXd& violations, const Eigen::MatrixXd& weights,
                                       const Eigen::VectorXd& ideal, double pbi_penalty);

class Moeadd final : public PopulationAlgorithm {
 public:
  static absl::StatusOr<std::unique_ptr<Moeadd>> Create(const MoeaddParams& params);

  std::string Name() const override { return "moeadd"; }
  int PopulationSize() const override { return static_cast<int>(weights_.rows()); }

  const Eigen::MatrixXd& Weights() const { return weights_; }
  const std::vector<std::vector<int>>& Neighbourhoods() const { return neighbourhoods_; }
  const Eigen::VectorXd& IdealPoint() const { return ideal_; }
  // Subregion (weight row) of each population member.
  const std::vector<int>& Subregions() const { return regions_; }

 private:
  Moeadd(const MoeaddParams& params, Eigen::MatrixXd weights);

  absl::StatusOr<DecisionMatrix> OffspringBatch() override;
  absl::Status Incorporate(const DecisionMatrix& candidates, const ObjectiveMatrix& objectives,
                           const Eigen::VectorXd& violations) override;
  void SaveExtraState(neuroaction::proto::AlgorithmState& state) const override;
  absl::Status RestoreExtraState(const neuroaction::proto::AlgorithmState& state) override;
  // Remeasured members move to the subregions of their new values.
  void ObjectivesRevised() override;

  // Subregion whose reference line is nearest to `objectives` (current z*).
  int Associate(const Eigen::VectorXd& objectives) const;

  MoeaddParams params_;
  Eigen::MatrixXd weights_;
  std::vector<std::vector<int>> neighbourhoods_;
  Eigen::VectorXd ideal_;
  std::vector<int> regions_;
};

}  // namespace neuroaction::moea
