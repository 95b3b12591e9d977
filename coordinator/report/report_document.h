// The report's documents, written from the computed tables, the comparison
// sentences and the figures: report.md (Markdown), report.html (one page,
// every image inlined as base64, so it opens offline and travels as one
// file), and tables.tex (LaTeX tabular environments, booktabs style).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/report/budget_comparison.h"
#include "coordinator/report/result_tables.h"
#include "coordinator/report/study_plots.h"

namespace neuroaction::coordinator::report {

struct ReportContent {
  std::string study_directory;
  std::string summary;  // one paragraph: what was read
  std::vector<Table1Row> table1;
  std::vector<Table2Row> table2;
  std::vector<std::string> table1_notes;  // CompareTable1WithPaper
  std::vector<std::string> table2_notes;
  std::optional<BudgetComparison> budget;  // with --compare-with
  std::vector<Figure> figures;         // plots
  std::vector<Figure> policy_figures;  // frame strips of chosen policies
};

std::string ReportMarkdown(const ReportContent& content);
std::string ReportLatex(const ReportContent& content);
// Reads every figure's PNG from `report_dir` to inline it.
absl::StatusOr<std::string> ReportHtml(const ReportContent& content, const std::string& report_dir);

}  // namespace neuroaction::coordinator::report
