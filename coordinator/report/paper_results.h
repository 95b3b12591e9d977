// The paper's published results (README "The report"; Sci. Rep. 16:7403, 2026,
// Tables 1-2) and the honest comparison of our ordering with theirs.
// Their HV is in their units, ours in ours (raw objectives, reference point
// (0, 0, 1)), so only orderings and marks compare, not magnitudes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coordinator/report/result_tables.h"

namespace neuroaction::coordinator::report {

struct PaperTable1Row {
  std::string algorithm;  // our name: "nsga2", ...
  double median_hv;
  std::string mark;  // "best", "=", "-"
  double dispersion;  // IQR
};

// Table 1 in the paper's row order.
const std::vector<PaperTable1Row>& PaperTable1();
std::optional<PaperTable1Row> PaperTable1For(const std::string& algorithm);

// Table 2: the medians and IQRs are images in the published text and not
// legible; the text gives NSGA-II's median and dispersion (as Table 1) and
// the CVs, about 0.15 (NSGA-II) and 0.25 (MORL-PG).
struct PaperTable2Row {
  std::string method;  // "nsga2", "morl-pg"
  std::optional<double> median_hv;
  std::optional<double> iqr;
  double cv;
};
const std::vector<PaperTable2Row>& PaperTable2();
std::optional<PaperTable2Row> PaperTable2For(const std::string& method);

// One sentence per objective set on which our ordering of the algorithms
// the paper also ran (by median HV) differs from the paper's, saying how;
// or one sentence that it agrees. Marks that differ are named too.
std::vector<std::string> CompareTable1WithPaper(const std::vector<Table1Row>& rows);

// The same for Table 2: which method has the larger median and the smaller
// CV, ours against the paper's (NSGA-II ahead with CV 0.15 vs 0.25).
std::vector<std::string> CompareTable2WithPaper(const std::vector<Table2Row>& rows);

}  // namespace neuroaction::coordinator::report
