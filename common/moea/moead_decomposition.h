// Pieces of the decomposition approach shared by MOEA/D and MOEA/DD: the
// weight vectors, their neighbourhoods and the scalarising functions of
// Zhang & Li 2007 (IEEE TEVC 11(6), Sec. II).
#pragma once

#include <vector>

#include "Eigen/Core"
#include "proto/moea_state.pb.h"
#include "absl/status/statusor.h"

namespace neuroaction::moea {

// `given` when non-empty (validated: `objectives` columns, finite,
// non-negative, no all-zero row), else UniformDirections(requested, objectives).
// `who` prefixes error messages.
absl::StatusOr<Eigen::MatrixXd> DecompositionWeights(const Eigen::MatrixXd& given, int requested, int objectives,
                                                     const char* who);

// For every weight row, the `size` rows nearest in Euclidean distance
// (itself first; ties by index). `size` must be in [1, rows].
std::vector<std::vector<int>> WeightNeighbourhoods(const Eigen::MatrixXd& weights, int size);

// max_k max(w_k, 1e-6) |f_k - z_k|.
double TchebycheffValue(const Eigen::VectorXd& objectives, const Eigen::VectorXd& weight, const Eigen::VectorXd& ideal);

// d1 + theta d2 with d1 = (f - z) . w / |w| and d2 = |f - z - d1 w / |w||.
double PbiValue(const Eigen::VectorXd& objectives, const Eigen::VectorXd& weight, const Eigen::VectorXd& ideal,
                double theta);

// d2 alone: distance from f - z to the line spanned by w.
double PerpendicularDistance(const Eigen::VectorXd& objectives, const Eigen::VectorXd& weight,
                             const Eigen::VectorXd& ideal);

// Saves the state both decomposition algorithms share (`weights`,
// `ideal_point`); RestoreDecompositionState reads it back.
void SaveDecompositionState(const Eigen::MatrixXd& weights, const Eigen::VectorXd& ideal,
                            neuroaction::proto::AlgorithmState& state);

// Restores the state both decomposition algorithms save (`weights`,
// `ideal_point`) after checking it against this instance: the weights must be
// the instance's own, the population one member per weight (or empty before
// the first Tell), the ideal point empty or of `objectives` coordinates.
// `algorithm` names the caller in error messages.
absl::StatusOr<Eigen::VectorXd> RestoreDecompositionState(const neuroaction::proto::AlgorithmState& state,
                                                         const char* algorithm, const Eigen::MatrixXd& weights,
                                                         Eigen::Index population_rows, int objectives);

}  // namespace neuroaction::moea
