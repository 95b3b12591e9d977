#include "coordinator/front.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/metrics/hypervolume.h"
#include "common/metrics/pareto.h"
#include "common/moea/constrained_sort.h"
#include "common/status/status_macros.h"

namespace neuroaction::coordinator {

absl::StatusOr<Front> ExtractFront(const Eigen::MatrixXd& decisions, const Eigen::MatrixXd& objectives,
                                   const Eigen::VectorXd& violations) {
  const bool constrained = violations.size() > 0 && (violations.array() > 0).any();
  if (violations.size() > 0 && violations.size() != objectives.rows()) {
    return absl::InvalidArgumentError(absl::StrCat("front: ", violations.size(), " violations for ",
                                                   objectives.rows(), " members"));
  }
  absl::StatusOr<std::vector<int>> non_dominated;
  if (constrained) {
    absl::StatusOr<std::vector<std::vector<int>>> fronts = moea::ConstrainedNonDominatedSort(objectives, violations);
    if (!fronts.ok()) return fronts.status();
    non_dominated = fronts->empty() ? std::vector<int>{} : fronts->front();
  } else {
    non_dominated = metrics::NonDominatedIndices(objectives);
  }
  if (!non_dominated.ok()) return non_dominated.status();
  std::vector<int> rows;
  for (int row : *non_dominated) {
    const bool copy = std::any_of(rows.begin(), rows.end(),
                                  [&](int kept) { return decisions.row(kept) == decisions.row(row); });
    if (!copy) rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) {
    for (Eigen::Index k = 0; k < objectives.cols(); ++k) {
      if (objectives(a, k) != objectives(b, k)) return objectives(a, k) < objectives(b, k);
    }
    return a < b;
  });
  Front front;
  front.rows = rows;
  front.decisions.resize(static_cast<Eigen::Index>(rows.size()), decisions.cols());
  front.objectives.resize(static_cast<Eigen::Index>(rows.size()), objectives.cols());
  for (size_t i = 0; i < rows.size(); ++i) {
    front.decisions.row(static_cast<Eigen::Index>(i)) = decisions.row(rows[i]);
    front.objectives.row(static_cast<Eigen::Index>(i)) = objectives.row(rows[i]);
  }
  if (violations.size() > 0) {
    front.violations.resize(static_cast<Eigen::Index>(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i) front.violations[static_cast<Eigen::Index>(i)] = violations[rows[i]];
  }
  return front;
}

absl::StatusOr<double> FeasibleFrontHypervolume(const Front& front, const Eigen::VectorXd& reference) {
  if (front.violations.size() == 0 || (front.violations.array() == 0).all()) {
    return FrontHypervolume(front.objectives, reference);
  }
  std::vector<Eigen::Index> feasible;
  for (Eigen::Index i = 0; i < front.violations.size(); ++i) {
    if (front.violations[i] == 0) feasible.push_back(i);
  }
  Eigen::MatrixXd points(static_cast<Eigen::Index>(feasible.size()), front.objectives.cols());
  for (size_t i = 0; i < feasible.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = front.objectives.row(feasible[i]);
  return FrontHypervolume(points, reference);
}

absl::StatusOr<double> FrontHypervolume(const Eigen::MatrixXd& points, const Eigen::VectorXd& reference) {
  if (points.cols() != reference.size()) {
    return absl::InvalidArgumentError(absl::StrCat("front hypervolume: points have ", points.cols(),
                                                   " objectives, the reference point ", reference.size()));
  }
  std::vector<Eigen::Index> inside;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if ((points.row(i).transpose().array() < reference.array()).all()) inside.push_back(i);
  }
  if (inside.empty()) return 0.0;
  metrics::PointSet set(static_cast<Eigen::Index>(inside.size()), points.cols());
  for (size_t i = 0; i < inside.size(); ++i) set.row(static_cast<Eigen::Index>(i)) = points.row(inside[i]);
  return metrics::Hypervolume(set, reference);
}

}  // namespace neuroaction::coordinator
