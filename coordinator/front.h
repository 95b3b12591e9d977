// The reported Pareto front of a population: its non-dominated members,
// each distinct policy once, and the hypervolume of their objectives.
#pragma once

#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"

namespace neuroaction::coordinator {

struct Front {
  std::vector<int> rows;       // population rows of the members
  Eigen::MatrixXd decisions;   // one member per row
  Eigen::MatrixXd objectives;  // the objectives the population holds for it
  // The members' constraint violations (0 = feasible); empty = unconstrained.
  Eigen::VectorXd violations;
};

// Non-dominated rows of `objectives`; of identical decision vectors only the
// first row is kept (an elitist population can hold copies of one policy).
// Members are ordered by objectives lexicographically (fastest first), ties by
// row, so the order is a function of the population alone. With violations
// (one per row, any positive) the front is the first front under constrained
// domination: the feasible non-dominated rows, or, when none is feasible,
// the non-dominated rows of least violation.
absl::StatusOr<Front> ExtractFront(const Eigen::MatrixXd& decisions, const Eigen::MatrixXd& objectives,
                                   const Eigen::VectorXd& violations = {});

// FrontHypervolume of the front's feasible members (all of them when it is
// unconstrained).
absl::StatusOr<double> FeasibleFrontHypervolume(const Front& front, const Eigen::VectorXd& reference);

// Hypervolume of `points` (rows) w.r.t. `reference`, counting only points that
// strictly dominate it; 0 when none does (metrics::Hypervolume would reject
// that set). Dominated points are allowed and change nothing.
absl::StatusOr<double> FrontHypervolume(const Eigen::MatrixXd& points, const Eigen::VectorXd& reference);

}  // namespace neuroaction::coordinator
