// What a larger budget buys: the test hypervolume of a study's algorithm
// groups against the same groups of another study of the same problem run
// at another budget (`neuroaction report DIR --compare-with OTHER`, e.g. the
// `large` suite against the `paper` suite).
//
// Groups are matched by name (DIR/runs/<name>); a group in only one study is
// listed as missing. Per matched group: each side's runs, evaluations per run
// (the median over its runs), median and IQR (R's type 7) of hv_test, the
// ratio of the medians (DIR / OTHER), the two-sided Wilcoxon rank-sum p of
// DIR's hv_test values against OTHER's and its mark at 0.05 from DIR's side:
// "+" DIR ranks significantly higher, "-" lower, "=" p >= 0.05.
//
// Two studies compare only when every matched group's runs k (seed-<k> on
// both sides) are the same problem: equal problem hashes
// (problem::ProblemSpecHash of the stored config: env, policy architecture,
// objective scaling, action mode), the same objectives and reference point,
// and the same test seeds.
#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/report/result_tables.h"
#include "coordinator/report/study_directory.h"

namespace neuroaction::coordinator::report {

struct BudgetSide {
  int runs = 0;
  double evaluations = 0;  // per run, the median over the runs
  double median_hv_test = 0;
  double iqr_hv_test = 0;
  std::vector<double> hv_test;  // per run, in run order
};

struct BudgetComparisonRow {
  std::string algorithm;  // the group's name
  std::string display;
  BudgetSide study;     // DIR
  BudgetSide compared;  // OTHER
  double ratio = 0;     // study.median_hv_test / compared.median_hv_test (0 when that is 0)
  SetStatistics test;   // p and mark of DIR's hv_test against OTHER's
};

struct BudgetComparison {
  std::string study_directory;
  std::string compared_directory;
  std::vector<BudgetComparisonRow> rows;
  std::vector<std::string> only_in_study;     // group names missing from OTHER
  std::vector<std::string> only_in_compared;  // group names missing from DIR
  std::string interpretation;  // one sentence from the numbers
};

// InvalidArgument "cannot compare STUDY with OTHER: <what differs, both
// values and the two run directories>" when a matched group's runs are not
// the same problem; NotFound when the studies share no algorithm group.
absl::StatusOr<BudgetComparison> CompareBudgets(const Study& study, const Study& compared);

inline constexpr char kBudgetComparisonHeader[] =
    "algorithm,runs,evaluations,median_hv_test,iqr_hv_test,compared_runs,compared_evaluations,"
    "compared_median_hv_test,compared_iqr_hv_test,ratio_median_hv_test,p_test,mark_test";

// An evaluation count as written: an integer as one (100000, not 1e+05), a
// median between two counts as a number (1000.5).
std::string EvaluationCount(double value);

// CSV with the header above (budget.csv); evaluations as EvaluationCount, other
// numbers in shortest round-trip form.
std::string BudgetComparisonCsv(const BudgetComparison& comparison);

}  // namespace neuroaction::coordinator::report
