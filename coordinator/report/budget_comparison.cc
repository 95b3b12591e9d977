#include "coordinator/report/budget_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/metrics/number_format.h"
#include "common/metrics/sample_statistics.h"
#include "common/problem/problem_spec_hash.h"
#include "coordinator/report/run_directory.h"

namespace neuroaction::coordinator::report {
namespace {

std::string Values(const Eigen::VectorXd& values) {
  std::vector<std::string> text;
  for (Eigen::Index i = 0; i < values.size(); ++i) text.push_back(metrics::FormatNumber(values[i]));
  return absl::StrCat("(", absl::StrJoin(text, ", "), ")");
}

std::string Seeds(const std::vector<uint64_t>& seeds) {
  return absl::StrCat(seeds.size(), " test seeds", seeds.empty() ? "" : absl::StrCat(" from ", seeds.front()));
}

// OK when run `a` (of the study) and run `b` (of the compared study) were
// scored on the same problem; else what differs, with both values.
absl::Status CheckSameProblem(const StoredRun& a, const StoredRun& b, const std::string& context) {
  absl::StatusOr<RunProblem> problem_a = LoadRunProblem(a);
  if (!problem_a.ok()) return problem_a.status();
  absl::StatusOr<RunProblem> problem_b = LoadRunProblem(b);
  if (!problem_b.ok()) return problem_b.status();
  const auto differ = [&](const std::string& value_a, const std::string& value_b, const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(context, ": their problems differ: ", a.directory, " has ", value_a,
                                                   " but ", b.directory, " has ", value_b, why));
  };
  const std::string hash_a = problem::ProblemSpecHash(problem_a->spec);
  const std::string hash_b = problem::ProblemSpecHash(problem_b->spec);
  if (hash_a != hash_b) {
    return differ(absl::StrCat("problem ", hash_a), hash_b,
                  " (the env, policy architecture, objective scaling or action mode differ)");
  }
  if (a.objective_names != b.objective_names) {
    return differ(absl::StrCat("objectives ", absl::StrJoin(a.objective_names, ",")),
                  absl::StrJoin(b.objective_names, ","), "");
  }
  if (a.reference_point.size() != b.reference_point.size() || a.reference_point != b.reference_point) {
    return differ(absl::StrCat("reference point ", Values(a.reference_point)), Values(b.reference_point), "");
  }
  if (problem_a->test_seeds != problem_b->test_seeds) {
    return differ(Seeds(problem_a->test_seeds), Seeds(problem_b->test_seeds), "");
  }
  return absl::OkStatus();
}

absl::StatusOr<BudgetSide> Side(const RunGroup& group) {
  BudgetSide side;
  side.runs = static_cast<int>(group.runs.size());
  std::vector<double> evaluations;
  for (const StoredRun& run : group.runs) evaluations.push_back(static_cast<double>(run.evaluations));
  absl::StatusOr<double> median_evaluations = metrics::Median(evaluations);
  if (!median_evaluations.ok()) return median_evaluations.status();
  side.evaluations = *median_evaluations;
  side.hv_test = Hypervolumes(group, ObjectiveSet::kTest);
  if (absl::Status s = Describe(side.hv_test, side.median_hv_test, side.iqr_hv_test); !s.ok()) {
    return s;
  }
  return side;
}

std::string Short(double value) { return absl::StrFormat("%.4g", value); }


std::string Budgets(const std::vector<BudgetComparisonRow>& rows) {
  std::set<double> study, compared;
  for (const BudgetComparisonRow& row : rows) {
    study.insert(row.study.evaluations);
    compared.insert(row.compared.evaluations);
  }
  if (study.size() != 1 || compared.size() != 1) return "At each group's own budgets";
  const double a = *study.begin(), b = *compared.begin();
  return absl::StrCat("With ", EvaluationCount(a), " evaluations per run against ", EvaluationCount(b),
                      b > 0 ? absl::StrFormat(" (%.3gx the budget)", a / b) : "");
}

// One sentence: per mark, which groups and by how much.
std::string Interpret(const BudgetComparison& comparison) {
  const auto clause = [&](const std::string& mark, const std::string& verb) -> std::string {
    std::vector<std::string> groups;
    for (const BudgetComparisonRow& row : comparison.rows) {
      if (row.test.mark != mark) continue;
      groups.push_back(absl::StrCat(row.display, " (", absl::StrFormat("%.3gx", row.ratio), ": ",
                                    Short(row.study.median_hv_test), " vs ", Short(row.compared.median_hv_test),
                                    ", p = ", absl::StrFormat("%.3g", row.test.p), ")"));
    }
    if (groups.empty()) return "";
    return absl::StrCat(verb, " for ", absl::StrJoin(groups, ", "));
  };
  std::vector<std::string> clauses;
  for (const auto& [mark, verb] : {std::pair<std::string, std::string>{"+", "significantly higher"},
                                   {"-", "significantly lower"},
                                   {"=", "not significantly different (p >= 0.05)"}}) {
    if (std::string text = clause(mark, verb); !text.empty()) clauses.push_back(text);
  }
  std::string sentence = absl::StrCat(Budgets(comparison.rows), ", the median test hypervolume was ",
                                      absl::StrJoin(clauses, "; "));
  if (!comparison.only_in_study.empty() || !comparison.only_in_compared.empty()) {
    std::vector<std::string> missing;
    if (!comparison.only_in_study.empty()) {
      missing.push_back(absl::StrCat(absl::StrJoin(comparison.only_in_study, ", "), " only in this study"));
    }
    if (!comparison.only_in_compared.empty()) {
      missing.push_back(absl::StrCat(absl::StrJoin(comparison.only_in_compared, ", "), " only in ",
                                     comparison.compared_directory));
    }
    absl::StrAppend(&sentence, " (not compared: ", absl::StrJoin(missing, "; "), ")");
  }
  return sentence + ".";
}

}  // namespace

absl::StatusOr<BudgetComparison> CompareBudgets(const Study& study, const Study& compared) {
  BudgetComparison comparison;
  comparison.study_directory = study.directory;
  comparison.compared_directory = compared.directory;
  const std::string context = absl::StrCat("cannot compare ", study.directory, " with ", compared.directory);
  const auto find = [](const Study& in, const std::string& name) -> const RunGroup* {
    for (const RunGroup& group : in.algorithms) {
      if (group.name == name && !group.runs.empty()) return &group;
    }
    return nullptr;
  };
  for (const RunGroup& group : study.algorithms) {
    if (group.runs.empty()) continue;
    const RunGroup* other = find(compared, group.name);
    if (!other) {
      comparison.only_in_study.push_back(group.name);
      continue;
    }
    for (size_t k = 0; k < std::min(group.runs.size(), other->runs.size()); ++k) {
      if (absl::Status s = CheckSameProblem(group.runs[k], other->runs[k], context); !s.ok()) return s;
    }
    BudgetComparisonRow row;
    row.algorithm = group.name;
    row.display = group.name == group.algorithm ? DisplayName(group.algorithm) : group.name;
    absl::StatusOr<BudgetSide> side = Side(group);
    if (!side.ok()) return side.status();
    row.study = *side;
    side = Side(*other);
    if (!side.ok()) return side.status();
    row.compared = *side;
    row.ratio = row.compared.median_hv_test != 0 ? row.study.median_hv_test / row.compared.median_hv_test : 0;
    if (absl::Status s = MarkAgainst(row.study.hv_test, row.compared.hv_test, row.test); !s.ok()) {
      return s;
    }
    row.test.median = row.study.median_hv_test;
    row.test.iqr = row.study.iqr_hv_test;
    comparison.rows.push_back(row);
  }
  for (const RunGroup& group : compared.algorithms) {
    if (!group.runs.empty() && !find(study, group.name)) comparison.only_in_compared.push_back(group.name);
  }
  if (comparison.rows.empty()) {
    return absl::NotFoundError(absl::StrCat(context, ": they share no algorithm group (", study.directory, ": ",
                                            absl::StrJoin(comparison.only_in_study, ", "), "; ", compared.directory,
                                            ": ", absl::StrJoin(comparison.only_in_compared, ", "), ")"));
  }
  comparison.interpretation = Interpret(comparison);
  return comparison;
}

std::string EvaluationCount(double value) {
  return value == std::floor(value) && std::abs(value) < 1e15 ? absl::StrCat(static_cast<int64_t>(value))
                                                             : metrics::FormatNumber(value);
}

std::string BudgetComparisonCsv(const BudgetComparison& comparison) {
  const auto number = [](double value) { return metrics::FormatNumber(value); };
  std::string csv = absl::StrCat(kBudgetComparisonHeader, "\n");
  for (const BudgetComparisonRow& row : comparison.rows) {
    absl::StrAppend(&csv, row.algorithm);
    for (const BudgetSide* side : {&row.study, &row.compared}) {
      absl::StrAppend(&csv, ",", side->runs, ",", EvaluationCount(side->evaluations), ",",
                      number(side->median_hv_test), ",", number(side->iqr_hv_test));
    }
    absl::StrAppend(&csv, ",", number(row.ratio), ",", number(row.test.p), ",", row.test.mark, "\n");
  }
  return csv;
}

}  // namespace neuroaction::coordinator::report
