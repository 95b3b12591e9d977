// `neuroaction report DIR`: the study's report regenerated from its stored
// runs alone, into DIR/report/:
//   table1.csv, table2.csv       (headers in result_tables.h)
//   tables.tex                   both tables as LaTeX
//   report.md, report.html       tables with the paper's numbers beside,
//                                the comparison sentences, every figure
//   hv_over_evaluations.png, dispersion.png, fronts_3d.png,
//   fronts_speed_right_lane.png  (study_plots.h; scripts and data in plots/)
//   policy_knee.png, policy_fastest.png, policy_right_lane.png
//                                frame strips of the knee, the fastest and
//                                the most right-lane-loyal policy (chosen on
//                                test objectives) of the best NSGA-II run
//                                (largest hv_test), driving its first test seed
//   budget.csv                   with `compare_with` (another study of the
//                                same problem at another budget): its test
//                                HV against this study's, per algorithm
//                                (budget_comparison.h), also in the documents,
//                                and budget_hv_test.png
// Progress goes to spdlog (stderr). A missing or incomplete run stops the
// report with an error naming it.
#pragma once

#include <string>

#include "absl/status/status.h"

namespace neuroaction::coordinator::report {

// `compare_with`: empty, or the directory of a study to compare budgets with;
// studies of different problems are refused before anything is written.
absl::Status WriteStudyReport(const std::string& directory, const std::string& compare_with = "");

}  // namespace neuroaction::coordinator::report
