// Tables 1 and 2 of the paper, recomputed from a study's stored runs.
//
// Table 1, per algorithm group (DIR/runs/<name>): the median and IQR (R's
// type 7) of the runs' hv_train and hv_test; the best group on each set is
// the one with the largest median (ties: the first); every other group gets
// the two-sided Wilcoxon rank-sum p of its values against the best's
// (metrics::WilcoxonRankSumTest, R's wilcox.test) and a mark at 0.05:
//   "best" the best group (its p is empty), "=" p >= 0.05,
//   "-" p < 0.05 and the group ranks below the best (W < n_a n_b / 2),
//   "+" p < 0.05 and it ranks above.
// Table 2, NSGA-II groups and baseline groups: median, IQR and the
// coefficient of variation as the paper computes it, IQR / median (its
// "dispersion 1.65e4 at median 1.1201e5, CV about 0.15"), on both sets, and
// the training episodes each run used (the median over the runs).
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/report/study_directory.h"

namespace neuroaction::coordinator::report {

struct SetStatistics {
  double median = 0;
  double iqr = 0;
  double p = 0;  // vs the best group; unused for the best
  std::string mark;  // "best", "=", "-", "+"
};

struct Table1Row {
  std::string algorithm;  // the group's name
  std::string display;    // "NSGA-II", ...
  int runs = 0;
  SetStatistics train;
  SetStatistics test;
};

struct Table2Row {
  std::string method;
  std::string display;
  int runs = 0;
  double median_train = 0, iqr_train = 0, cv_train = 0;
  double median_test = 0, iqr_test = 0, cv_test = 0;
  double episodes = 0;
};

// The runs' hypervolumes on `set`, in run order.
std::vector<double> Hypervolumes(const RunGroup& group, ObjectiveSet set);

// Median and IQR (R's type 7) of `values`; InvalidArgument when empty.
absl::Status Describe(const std::vector<double>& values, double& median, double& iqr);

// statistics.p and .mark of `values` against `reference`: the two-sided
// Wilcoxon rank-sum p and the mark at 0.05 ("=", "-" or "+", as above, with
// `reference` in the best group's place).
absl::Status MarkAgainst(const std::vector<double>& values, const std::vector<double>& reference,
                         SetStatistics& statistics);

absl::StatusOr<std::vector<Table1Row>> ComputeTable1(const Study& study);
absl::StatusOr<std::vector<Table2Row>> ComputeTable2(const Study& study);

inline constexpr char kTable1Header[] =
    "algorithm,runs,median_hv_train,iqr_hv_train,p_train,mark_train,median_hv_test,iqr_hv_test,p_test,mark_test";
inline constexpr char kTable2Header[] =
    "method,runs,median_hv_train,iqr_hv_train,cv_hv_train,median_hv_test,iqr_hv_test,cv_hv_test,episodes";

// CSV with the headers above; numbers in shortest round-trip form.
std::string Table1Csv(const std::vector<Table1Row>& rows);
std::string Table2Csv(const std::vector<Table2Row>& rows);

// "NSGA-II" for "nsga2", ..., "MORL-PG" for "morl-pg"; other names as they are.
std::string DisplayName(const std::string& algorithm);

}  // namespace neuroaction::coordinator::report
