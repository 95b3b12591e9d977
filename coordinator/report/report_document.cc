#include "coordinator/report/report_document.h"

#include <filesystem>
#include <optional>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "common/io/file.h"
#include "coordinator/report/paper_results.h"

namespace neuroaction::coordinator::report {
namespace {

// A table as cells; each document format renders it its own way.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string Short(double value) { return absl::StrFormat("%.4g", value); }
std::string PValue(const SetStatistics& s) { return s.mark == "best" ? "" : absl::StrFormat("%.3g", s.p); }
std::string Optional(const std::optional<double>& value) { return value ? Short(*value) : "n/a"; }

Table Table1Cells(const std::vector<Table1Row>& rows) {
  Table table;
  table.header = {"algorithm", "runs", "median HV train", "IQR", "p", "mark", "median HV test", "IQR", "p", "mark",
                  "paper median HV", "paper IQR", "paper mark"};
  for (const Table1Row& row : rows) {
    const std::optional<PaperTable1Row> paper = PaperTable1For(row.algorithm);
    table.rows.push_back({row.display, absl::StrCat(row.runs), Short(row.train.median), Short(row.train.iqr),
                          PValue(row.train), row.train.mark, Short(row.test.median), Short(row.test.iqr),
                          PValue(row.test), row.test.mark, paper ? Short(paper->median_hv) : "n/a",
                          paper ? Short(paper->dispersion) : "n/a", paper ? paper->mark : "n/a"});
  }
  return table;
}

Table Table2Cells(const std::vector<Table2Row>& rows) {
  Table table;
  table.header = {"method", "runs", "median HV train", "IQR", "CV", "median HV test", "IQR", "CV", "episodes",
                  "paper median HV", "paper CV"};
  for (const Table2Row& row : rows) {
    const std::optional<PaperTable2Row> paper = PaperTable2For(row.method);
    table.rows.push_back({row.display, absl::StrCat(row.runs), Short(row.median_train), Short(row.iqr_train),
                          absl::StrFormat("%.3f", row.cv_train), Short(row.median_test), Short(row.iqr_test),
                          absl::StrFormat("%.3f", row.cv_test), absl::StrFormat("%.0f", row.episodes),
                          paper ? Optional(paper->median_hv) : "n/a", paper ? absl::StrFormat("%.2f", paper->cv) : "n/a"});
  }
  return table;
}

Table BudgetCells(const BudgetComparison& comparison) {
  Table table;
  table.header = {"algorithm", "runs", "evaluations / run", "median HV test", "IQR", "compared runs",
                  "compared evaluations / run", "compared median HV test", "compared IQR", "ratio", "p", "mark"};
  for (const BudgetComparisonRow& row : comparison.rows) {
    table.rows.push_back({row.display, absl::StrCat(row.study.runs), absl::StrFormat("%.0f", row.study.evaluations),
                          Short(row.study.median_hv_test), Short(row.study.iqr_hv_test),
                          absl::StrCat(row.compared.runs), absl::StrFormat("%.0f", row.compared.evaluations),
                          Short(row.compared.median_hv_test), Short(row.compared.iqr_hv_test),
                          absl::StrFormat("%.3g", row.ratio), absl::StrFormat("%.3g", row.test.p), row.test.mark});
  }
  return table;
}

std::string BudgetCaption(const BudgetComparison& comparison) {
  return absl::StrCat("Budget comparison: test hypervolume of this study's runs against those of ",
                      comparison.compared_directory,
                      " (same problem and test seeds, another budget): median and IQR on each side, ratio of the "
                      "medians (this study / compared), two-sided Wilcoxon rank-sum p and the mark at 0.05 from this "
                      "study's side (+ higher, - lower, = no significant difference).");
}

std::string MarkdownTable(const Table& table) {
  std::string text = absl::StrCat("| ", absl::StrJoin(table.header, " | "), " |\n|");
  for (size_t i = 0; i < table.header.size(); ++i) text += " --- |";
  text += "\n";
  for (const auto& row : table.rows) absl::StrAppend(&text, "| ", absl::StrJoin(row, " | "), " |\n");
  return text;
}

std::string Html(const std::string& text) {
  return absl::StrReplaceAll(text, {{"&", "&amp;"}, {"<", "&lt;"}, {">", "&gt;"}, {"\"", "&quot;"}});
}

std::string HtmlTable(const Table& table) {
  std::string text = "<table>\n<tr>";
  for (const std::string& cell : table.header) absl::StrAppend(&text, "<th>", Html(cell), "</th>");
  text += "</tr>\n";
  for (const auto& row : table.rows) {
    text += "<tr>";
    for (const std::string& cell : row) absl::StrAppend(&text, "<td>", Html(cell), "</td>");
    text += "</tr>\n";
  }
  return text + "</table>\n";
}

std::string Latex(const std::string& text) {
  return absl::StrReplaceAll(text, {{"\\", "\\textbackslash{}"}, {"&", "\\&"}, {"%", "\\%"}, {"_", "\\_"},
                                    {"#", "\\#"}, {"$", "\\$"}, {"{", "\\{"}, {"}", "\\}"}});
}

std::string LatexTable(const Table& table, const std::string& caption, const std::string& label) {
  std::string text = absl::StrCat("\\begin{table}[ht]\n\\centering\n\\caption{", Latex(caption), "}\n\\label{", label,
                                  "}\n\\begin{tabular}{l", std::string(table.header.size() - 1, 'r'),
                                  "}\n\\toprule\n");
  std::vector<std::string> header;
  for (const std::string& cell : table.header) header.push_back(Latex(cell));
  absl::StrAppend(&text, absl::StrJoin(header, " & "), " \\\\\n\\midrule\n");
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (const std::string& cell : row) cells.push_back(Latex(cell));
    absl::StrAppend(&text, absl::StrJoin(cells, " & "), " \\\\\n");
  }
  return text + "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
}

constexpr char kTable1Caption[] =
    "Table 1: hypervolume per algorithm across runs (median, IQR), Wilcoxon rank-sum p against the best and its mark "
    "at 0.05, on the training seeds and on the held-out test seeds; the paper's values (its units) beside.";
constexpr char kTable2Caption[] =
    "Table 2: NSGA-II vs the MORL-PG baseline at equal sample cost: median, IQR and CV = IQR / median of the "
    "hypervolume, and the training episodes each run used; the paper's values beside (its Table 2 medians are not "
    "legible in the published text).";

}  // namespace

std::string ReportMarkdown(const ReportContent& content) {
  std::string text = absl::StrCat("# NeuroAction study report\n\n", content.summary, "\n\n## Table 1\n\n",
                                  kTable1Caption, "\n\n", MarkdownTable(Table1Cells(content.table1)), "\n");
  for (const std::string& note : content.table1_notes) absl::StrAppend(&text, "- ", note, "\n");
  absl::StrAppend(&text, "\n## Table 2\n\n", kTable2Caption, "\n\n");
  if (content.table2.empty()) {
    text += "No NSGA-II group or baseline in this study.\n";
  } else {
    absl::StrAppend(&text, MarkdownTable(Table2Cells(content.table2)), "\n");
  }
  for (const std::string& note : content.table2_notes) absl::StrAppend(&text, "- ", note, "\n");
  if (content.budget) {
    absl::StrAppend(&text, "\n## Budget comparison\n\n", BudgetCaption(*content.budget), "\n\n",
                    MarkdownTable(BudgetCells(*content.budget)), "\n", content.budget->interpretation, "\n");
  }
  absl::StrAppend(&text, "\n## Figures\n\n");
  for (const std::vector<Figure>* figures : {&content.figures, &content.policy_figures}) {
    for (const Figure& figure : *figures) {
      absl::StrAppend(&text, "### ", figure.title, "\n\n![", figure.title, "](", figure.file, ")\n\n", figure.caption,
                      "\n\n");
    }
  }
  absl::StrAppend(&text, "The tables are also in table1.csv, table2.csv", content.budget ? ", budget.csv" : "",
                  " and tables.tex beside this file.\n");
  return text;
}

std::string ReportLatex(const ReportContent& content) {
  std::string text = "% NeuroAction study report tables; needs \\usepackage{booktabs}.\n";
  absl::StrAppend(&text, LatexTable(Table1Cells(content.table1), kTable1Caption, "tab:hv"), "\n");
  if (!content.table2.empty()) absl::StrAppend(&text, LatexTable(Table2Cells(content.table2), kTable2Caption, "tab:morl"));
  if (content.budget) {
    absl::StrAppend(&text, "\n", LatexTable(BudgetCells(*content.budget), BudgetCaption(*content.budget), "tab:budget"));
  }
  return text;
}

absl::StatusOr<std::string> ReportHtml(const ReportContent& content, const std::string& report_dir) {
  std::string text = absl::StrCat(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>NeuroAction study report</title>\n",
      "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
      "table{border-collapse:collapse;margin:1em 0;font-size:90%}th,td{border:1px solid #bbb;padding:3px 8px;"
      "text-align:right}th{background:#eef}td:first-child,th:first-child{text-align:left}img{max-width:100%;"
      "border:1px solid #ddd}figure{margin:1.5em 0}figcaption{font-size:90%;color:#444}</style>\n</head>\n<body>\n",
      "<h1>NeuroAction study report</h1>\n<p>", Html(content.summary), "</p>\n<h2>Table 1</h2>\n<p>",
      Html(kTable1Caption), "</p>\n", HtmlTable(Table1Cells(content.table1)), "<ul>\n");
  for (const std::string& note : content.table1_notes) absl::StrAppend(&text, "<li>", Html(note), "</li>\n");
  absl::StrAppend(&text, "</ul>\n<h2>Table 2</h2>\n<p>", Html(kTable2Caption), "</p>\n");
  if (!content.table2.empty()) absl::StrAppend(&text, HtmlTable(Table2Cells(content.table2)));
  text += "<ul>\n";
  for (const std::string& note : content.table2_notes) absl::StrAppend(&text, "<li>", Html(note), "</li>\n");
  text += "</ul>\n";
  if (content.budget) {
    absl::StrAppend(&text, "<h2>Budget comparison</h2>\n<p>", Html(BudgetCaption(*content.budget)), "</p>\n",
                    HtmlTable(BudgetCells(*content.budget)), "<p>", Html(content.budget->interpretation), "</p>\n");
  }
  text += "<h2>Figures</h2>\n";
  for (const std::vector<Figure>* figures : {&content.figures, &content.policy_figures}) {
    for (const Figure& figure : *figures) {
      absl::StatusOr<std::string> png = io::ReadFile((std::filesystem::path(report_dir) / figure.file).string());
      if (!png.ok()) return png.status();
      absl::StrAppend(&text, "<figure>\n<h3>", Html(figure.title), "</h3>\n<img alt=\"", Html(figure.title),
                      "\" src=\"data:image/png;base64,", absl::Base64Escape(*png), "\">\n<figcaption>",
                      Html(figure.caption), "</figcaption>\n</figure>\n");
    }
  }
  return text + "</body>\n</html>\n";
}

}  // namespace neuroaction::coordinator::report
