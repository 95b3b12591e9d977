#include "coordinator/report/front_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/metrics/knee_point.h"
#include "common/metrics/number_format.h"
#include "common/metrics/pareto.h"
#include "common/problem/objective_set.h"

namespace neuroaction::coordinator::report {
namespace {

// Every column a front of any objective set can have, in column order (the
// lane-changes set's fourth column after the paper's three).
const std::vector<std::string>& ColumnNames() {
  static const std::vector<std::string> names = problem::ColumnNamesOf(problem::ObjectiveSet::kLaneChanges);
  return names;
}

std::string ObjectiveName(int k) { return ColumnNames()[static_cast<size_t>(k)]; }

std::string ObjectiveList() { return absl::StrJoin(ColumnNames(), ", "); }

int ColumnCount() { return static_cast<int>(ColumnNames().size()); }

// "name=value,..." -> (objective, value) pairs; each objective at most once.
absl::StatusOr<std::vector<std::pair<int, double>>> ParseAssignments(const std::string& text, const char* flag) {
  std::vector<std::pair<int, double>> items;
  for (absl::string_view item : absl::StrSplit(text, ',')) {
    const std::vector<absl::string_view> parts = absl::StrSplit(item, absl::MaxSplits('=', 1));
    int objective = -1;
    for (int k = 0; k < ColumnCount(); ++k) {
      if (std::string(parts[0]) == ObjectiveName(k)) objective = k;
    }
    if (parts.size() != 2 || objective < 0) {
      return absl::InvalidArgumentError(absl::StrCat("--", flag, ": '", item, "' is not OBJECTIVE=NUMBER with ",
                                                     "OBJECTIVE one of ", ObjectiveList()));
    }
    double value = 0;
    if (!absl::SimpleAtod(parts[1], &value) || !std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", flag, ": '", parts[1], "' in '", item, "' is not a finite number"));
    }
    for (const auto& [seen, unused] : items) {
      if (seen == objective) {
        return absl::InvalidArgumentError(absl::StrCat("--", flag, ": ", parts[0], " is given twice"));
      }
    }
    items.emplace_back(objective, value);
  }
  return items;
}

}  // namespace

absl::StatusOr<Eigen::VectorXd> ParsePreference(const std::string& text) {
  absl::StatusOr<std::vector<std::pair<int, double>>> items = ParseAssignments(text, "prefer");
  if (!items.ok()) return items.status();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(ColumnCount());
  for (const auto& [objective, weight] : *items) {
    if (weight < 0) {
      return absl::InvalidArgumentError(absl::StrCat("--prefer: the weight of ", ObjectiveName(objective),
                                                     " is ", metrics::FormatNumber(weight), ", expected >= 0"));
    }
    weights[objective] = weight;
  }
  if (weights.sum() <= 0) return absl::InvalidArgumentError("--prefer: every weight is 0, expected one above 0");
  return weights;
}

absl::StatusOr<std::vector<std::pair<int, double>>> ParseMaxima(const std::string& text) {
  return ParseAssignments(text, "max");
}

std::string DescribeRule(const SelectionRule& rule) {
  std::string text;
  if (rule.kind == SelectionRule::Kind::kKnee) {
    text = "knee";
  } else {
    std::vector<std::string> items;
    for (Eigen::Index k = 0; k < rule.weights.size(); ++k) {
      if (rule.weights[k] > 0) {
        items.push_back(absl::StrCat(ObjectiveName(static_cast<int>(k)), "=",
                                     metrics::FormatNumber(rule.weights[k])));
      }
    }
    text = absl::StrCat("prefer ", absl::StrJoin(items, ","));
  }
  if (!rule.maxima.empty()) {
    std::vector<std::string> items;
    for (const auto& [k, bound] : rule.maxima) {
      items.push_back(absl::StrCat(ObjectiveName(k), "=", metrics::FormatNumber(bound)));
    }
    absl::StrAppend(&text, " max ", absl::StrJoin(items, ","));
  }
  return text;
}

absl::StatusOr<int> SelectPolicy(const Eigen::MatrixXd& objectives, const SelectionRule& rule) {
  if (objectives.rows() == 0) return absl::InvalidArgumentError("the front is empty: no policy to select");
  auto named = [&](int k) { return k < objectives.cols(); };
  for (const auto& [k, bound] : rule.maxima) {
    if (!named(k)) {
      return absl::InvalidArgumentError(absl::StrCat("the front has no ", ObjectiveName(k), " column (", objectives.cols(),
                                                     " columns)"));
    }
  }
  for (Eigen::Index k = objectives.cols(); k < rule.weights.size(); ++k) {
    if (rule.weights[k] > 0) {
      return absl::InvalidArgumentError(absl::StrCat("the front has no ", ObjectiveName(static_cast<int>(k)),
                                                     " column (", objectives.cols(), " columns)"));
    }
  }
  std::vector<int> feasible;
  for (int i = 0; i < objectives.rows(); ++i) {
    bool ok = true;
    for (const auto& [k, bound] : rule.maxima) ok = ok && objectives(i, k) <= bound;
    if (ok) feasible.push_back(i);
  }
  if (feasible.empty()) {
    const auto& [k, bound] = rule.maxima.front();
    Eigen::Index best = 0;
    objectives.col(k).minCoeff(&best);
    return absl::FailedPreconditionError(absl::StrCat(
        "no policy of the front has ", ObjectiveName(k), " <= ",
        metrics::FormatNumber(bound), " (with every --max bound); the smallest ",
        ObjectiveName(k), " is ", metrics::FormatNumber(objectives(best, k)),
        ", policy ", best));
  }
  Eigen::MatrixXd subset(static_cast<Eigen::Index>(feasible.size()), objectives.cols());
  for (size_t i = 0; i < feasible.size(); ++i) subset.row(static_cast<Eigen::Index>(i)) = objectives.row(feasible[i]);
  absl::StatusOr<std::vector<int>> non_dominated = metrics::NonDominatedIndices(subset);
  if (!non_dominated.ok()) return non_dominated.status();
  Eigen::MatrixXd candidates(static_cast<Eigen::Index>(non_dominated->size()), objectives.cols());
  std::vector<int> ids;
  for (size_t i = 0; i < non_dominated->size(); ++i) {
    candidates.row(static_cast<Eigen::Index>(i)) = subset.row((*non_dominated)[i]);
    ids.push_back(feasible[static_cast<size_t>((*non_dominated)[i])]);
  }
  if (rule.kind == SelectionRule::Kind::kKnee) {
    absl::StatusOr<int> knee = metrics::KneePointIndex(candidates);
    if (!knee.ok()) return knee.status();
    return ids[static_cast<size_t>(*knee)];
  }
  const Eigen::RowVectorXd low = candidates.colwise().minCoeff();
  const Eigen::RowVectorXd high = candidates.colwise().maxCoeff();
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < candidates.rows(); ++i) {
    double score = 0;
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(rule.weights.size(), candidates.cols()); ++k) {
      const double range = high[k] - low[k];
      if (rule.weights[k] > 0 && range > 0) score += rule.weights[k] * ((candidates(i, k) - low[k]) / range);
    }
    if (score < best_score) {
      best_score = score;
      best = ids[static_cast<size_t>(i)];
    }
  }
  return best;
}

}  // namespace neuroaction::coordinator::report
