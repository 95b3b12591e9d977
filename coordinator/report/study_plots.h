// The report's figures, drawn by gnuplot's pngcairo terminal (Debian's
// gnuplot-nox): a data file and a script per figure in DIR/report/plots/,
// then `gnuplot SCRIPT` run there. The scripts stay in plots/, so a figure
// can be restyled and redrawn by hand (`cd plots && gnuplot fronts_3d.gp`
// writes ../fronts_3d.png).
#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/report/budget_comparison.h"
#include "coordinator/report/result_tables.h"
#include "coordinator/report/study_directory.h"

namespace neuroaction::coordinator::report {

struct Figure {
  std::string file;     // PNG name under DIR/report/
  std::string title;
  std::string caption;
};

// hv_over_evaluations.png: per algorithm group, the median over runs of the
// generations.csv hv (training objectives of the population's front) at each
// evaluation count, with the interquartile band (rows matched by index, up
// to the shortest run).
absl::StatusOr<Figure> PlotHypervolumeHistory(const Study& study, const std::string& report_dir);

// dispersion.png (the paper's Fig. 2): normalised dispersion IQR / median of
// each group's hv_train and hv_test, as bars.
absl::StatusOr<Figure> PlotDispersion(const std::vector<Table1Row>& rows, const std::string& report_dir);

// fronts_3d.png and fronts_speed_right_lane.png (Fig. 3): each algorithm
// group's best run (largest hv_test), its front's training objectives drawn
// as rewards (-speed, -right_lane, collision), in 3-D and as the speed vs
// right-lane projection.
absl::StatusOr<std::vector<Figure>> PlotFronts(const Study& study, const std::string& report_dir);

// budget_hv_test.png (with --compare-with): per compared algorithm group, a
// box (median, quartiles, whiskers to the extremes) and the points of its
// runs' hv_test at each of the two budgets.
absl::StatusOr<Figure> PlotBudgetComparison(const BudgetComparison& comparison, const std::string& report_dir);

// Runs gnuplot on `script` in `directory` and writes the PNG it draws to
// `png` (io::WriteFile) and its messages to `script`.log; FailedPrecondition
// when gnuplot is not installed, Internal with gnuplot's messages when it
// fails.
absl::Status RunGnuplot(const std::string& directory, const std::string& script, const std::string& png);

}  // namespace neuroaction::coordinator::report
