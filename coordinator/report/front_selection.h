// Choosing one policy from a front without retraining (`neuroaction
// select`). Objectives are minimised (columns speed, right_lane, collision,
// and lane_changes for the lane-changes objective set). A choice is made on one objective set (train or test) of a
// front:
//  1. `maxima` keeps the members whose objective k is <= its bound
//     ("collision=0": no crash in any episode of that set);
//  2. of those, the members non-dominated on that set are the candidates;
//  3. kKnee: the knee of the candidates (metrics::KneePointIndex: farthest
//     from the hyperplane through the extremes after normalising each
//     objective to [0, 1] over the candidates);
//     kPrefer: the smallest weighted sum of normalised objectives,
//     sum_k w_k (f_k - min_k) / (max_k - min_k), min and max over the
//     candidates (a term is 0 where max_k = min_k); weights need not sum to
//     1, objectives not named weigh 0. "speed=1" is the fastest member,
//     "right_lane=1" the most right-lane-loyal.
// Ties go to the lowest policy id.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"

namespace neuroaction::coordinator::report {

struct SelectionRule {
  enum class Kind { kKnee, kPrefer };
  Kind kind = Kind::kKnee;
  // kPrefer: one weight per column (speed, right_lane, collision,
  // lane_changes); missing trailing weights are 0.
  Eigen::VectorXd weights;
  std::vector<std::pair<int, double>> maxima;          // (objective, bound)
};

// "speed=0.7,right_lane=0.3" -> weights; InvalidArgument naming the bad item
// (unknown objective, a negative or non-finite weight, all weights zero, an
// objective twice).
absl::StatusOr<Eigen::VectorXd> ParsePreference(const std::string& text);
// "collision=0,speed=-20" -> bounds; InvalidArgument naming the bad item.
absl::StatusOr<std::vector<std::pair<int, double>>> ParseMaxima(const std::string& text);

// "knee", "prefer speed=0.7,right_lane=0.3", with " max collision=0" appended.
std::string DescribeRule(const SelectionRule& rule);

// Row of `objectives` (one policy per row) chosen by `rule`.
// FailedPrecondition when no row meets the maxima (naming the best value
// there is), InvalidArgument for an empty front.
absl::StatusOr<int> SelectPolicy(const Eigen::MatrixXd& objectives, const SelectionRule& rule);

}  // namespace neuroaction::coordinator::report
