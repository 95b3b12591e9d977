#include "coordinator/report/study_report.h"

#include <filesystem>
#include <optional>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/io/file.h"
#include "coordinator/report/budget_comparison.h"
#include "coordinator/report/front_selection.h"
#include "coordinator/report/paper_results.h"
#include "coordinator/report/policy_drive.h"
#include "coordinator/report/report_document.h"
#include "coordinator/report/result_tables.h"
#include "coordinator/report/study_plots.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator::report {
namespace {

namespace fs = std::filesystem;

std::string Vector(const Eigen::MatrixXd& front, int id) {
  std::vector<std::string> values;
  for (Eigen::Index k = 0; k < front.cols(); ++k) values.push_back(absl::StrFormat("%.3f", front(id, k)));
  return absl::StrCat("(", absl::StrJoin(values, ", "), ")");
}

// The frame strips of the best NSGA-II run's knee, fastest and right-lane policies.
absl::StatusOr<std::vector<Figure>> RenderChosenPolicies(const Study& study, const std::string& report_dir) {
  const RunGroup* group = nullptr;
  for (const RunGroup& candidate : study.algorithms) {
    if (candidate.algorithm == "nsga2" && !candidate.runs.empty()) {
      group = &candidate;
      break;
    }
  }
  std::string which = "NSGA-II";
  if (!group) {
    for (const RunGroup& candidate : study.algorithms) {
      if (!candidate.runs.empty()) {
        group = &candidate;
        break;
      }
    }
    if (!group) return std::vector<Figure>{};
    which = absl::StrCat(group->name, " (the study has no NSGA-II runs)");
  }
  std::vector<const StoredRun*> runs;
  for (const StoredRun& run : group->runs) runs.push_back(&run);
  const StoredRun& run = BestRun(runs, ObjectiveSet::kTest);
  absl::StatusOr<RunProblem> problem = LoadRunProblem(run);
  if (!problem.ok()) return problem.status();
  const uint64_t seed = problem->test_seeds.front();

  struct Choice {
    const char* file;
    const char* title;
    SelectionRule rule;
  };
  SelectionRule knee;
  SelectionRule fastest{SelectionRule::Kind::kPrefer, Eigen::Vector2d(1, 0), {}};
  SelectionRule right_lane{SelectionRule::Kind::kPrefer, Eigen::Vector2d(0, 1), {}};
  const std::vector<Choice> choices = {{"policy_knee.png", "The knee policy (paper Figs. 4-5)", knee},
                                       {"policy_fastest.png", "The fastest policy", fastest},
                                       {"policy_right_lane.png", "The most right-lane-loyal policy", right_lane}};
  std::vector<Figure> figures;
  for (const Choice& choice : choices) {
    absl::StatusOr<int> id = SelectPolicy(run.front_test, choice.rule);
    if (!id.ok()) return id.status();
    absl::StatusOr<policy::MlpPolicy> policy = LoadPolicyFor(PolicyPath(run, *id), problem->spec);
    if (!policy.ok()) return policy.status();
    problem::ProblemSpec spec = problem->spec;
    spec.architecture = policy->architecture();
    spdlog::info("report: rendering {} policy {} of {} on test seed {}", DescribeRule(choice.rule), *id,
                 run.directory, seed);
    if (absl::Status s = RenderPolicyStrip(*policy, spec, seed, 5, 3, (fs::path(report_dir) / choice.file).string());
        !s.ok()) {
      return s;
    }
    figures.push_back(Figure{
        choice.file, choice.title,
        absl::StrCat("Policy ", *id, " (", DescribeRule(choice.rule), " on test objectives) of the best ", which,
                     " run, ", fs::relative(run.directory, study.directory).string(), ", driving its first test seed ",
                     seed, ". Objectives (", absl::StrJoin(run.objective_names, ", "), "; minimised) on the test seeds ",
                     Vector(run.front_test, *id), ", on the training seeds ", Vector(run.front_train, *id),
                     ". Every 5th step is shown.")});
  }
  return figures;
}

}  // namespace

absl::Status WriteStudyReport(const std::string& directory, const std::string& compare_with) {
  spdlog::info("report: reading the runs of {}", directory);
  absl::StatusOr<Study> study = LoadStudy(directory);
  if (!study.ok()) return study.status();
  // The comparison is checked before anything is written: studies of
  // different problems leave no report behind.
  std::optional<BudgetComparison> budget;
  if (!compare_with.empty()) {
    spdlog::info("report: reading the runs of {} to compare with", compare_with);
    absl::StatusOr<Study> compared = LoadStudy(compare_with);
    if (!compared.ok()) {
      return absl::Status(compared.status().code(), absl::StrCat("--compare-with: ", compared.status().message()));
    }
    absl::StatusOr<BudgetComparison> comparison = CompareBudgets(*study, *compared);
    if (!comparison.ok()) return comparison.status();
    budget = *std::move(comparison);
  }
  int run_count = 0;
  for (const std::vector<RunGroup>* groups : {&study->algorithms, &study->baselines}) {
    for (const RunGroup& group : *groups) run_count += static_cast<int>(group.runs.size());
  }
  const std::string report_dir = (fs::path(directory) / "report").string();
  std::error_code error;
  fs::create_directories(report_dir, error);
  if (error) return absl::FailedPreconditionError(absl::StrCat("cannot create '", report_dir, "': ", error.message()));

  ReportContent content;
  content.study_directory = directory;
  absl::StatusOr<std::vector<Table1Row>> table1 = ComputeTable1(*study);
  if (!table1.ok()) return table1.status();
  absl::StatusOr<std::vector<Table2Row>> table2 = ComputeTable2(*study);
  if (!table2.ok()) return table2.status();
  content.table1 = *table1;
  content.table2 = *table2;
  content.table1_notes = CompareTable1WithPaper(content.table1);
  content.table2_notes = CompareTable2WithPaper(content.table2);
  content.summary = absl::StrCat(
      "Regenerated by `neuroaction report` from the ", run_count, " stored runs of ", directory, " (",
      study->algorithms.size(), " algorithm group(s), ", study->baselines.size(),
      " baseline group(s)). Hypervolume in our units: raw objectives (speed, right_lane, collision), reference point "
      "of each run's summary.json; the paper's numbers are in its own units, so orderings and marks compare, "
      "magnitudes do not.");
  if (absl::Status s = io::WriteFile((fs::path(report_dir) / "table1.csv").string(), Table1Csv(content.table1)); !s.ok()) {
    return s;
  }
  if (absl::Status s = io::WriteFile((fs::path(report_dir) / "table2.csv").string(), Table2Csv(content.table2)); !s.ok()) {
    return s;
  }
  spdlog::info("report: tables of {} algorithm group(s) and {} Table 2 row(s) written", content.table1.size(),
               content.table2.size());
  if (budget) {
    if (absl::Status s = io::WriteFile((fs::path(report_dir) / "budget.csv").string(), BudgetComparisonCsv(*budget));
        !s.ok()) {
      return s;
    }
    spdlog::info("report: budget comparison of {} group(s) with {} written: {}", budget->rows.size(), compare_with,
                 budget->interpretation);
    content.budget = budget;
  }

  spdlog::info("report: plotting with gnuplot");
  absl::StatusOr<Figure> history = PlotHypervolumeHistory(*study, report_dir);
  if (!history.ok()) return history.status();
  absl::StatusOr<Figure> dispersion = PlotDispersion(content.table1, report_dir);
  if (!dispersion.ok()) return dispersion.status();
  absl::StatusOr<std::vector<Figure>> fronts = PlotFronts(*study, report_dir);
  if (!fronts.ok()) return fronts.status();
  content.figures = {*history, *dispersion};
  content.figures.insert(content.figures.end(), fronts->begin(), fronts->end());
  if (content.budget) {
    absl::StatusOr<Figure> budget_figure = PlotBudgetComparison(*content.budget, report_dir);
    if (!budget_figure.ok()) return budget_figure.status();
    content.figures.push_back(*budget_figure);
  }

  absl::StatusOr<std::vector<Figure>> strips = RenderChosenPolicies(*study, report_dir);
  if (!strips.ok()) return strips.status();
  content.policy_figures = *strips;

  if (absl::Status s = io::WriteFile((fs::path(report_dir) / "report.md").string(), ReportMarkdown(content)); !s.ok()) {
    return s;
  }
  if (absl::Status s = io::WriteFile((fs::path(report_dir) / "tables.tex").string(), ReportLatex(content)); !s.ok()) {
    return s;
  }
  absl::StatusOr<std::string> html = ReportHtml(content, report_dir);
  if (!html.ok()) return html.status();
  if (absl::Status s = io::WriteFile((fs::path(report_dir) / "report.html").string(), *html); !s.ok()) return s;
  spdlog::info("report: wrote {}/report.html, report.md, tables.tex, table1.csv, table2.csv and {} figures", report_dir,
               content.figures.size() + content.policy_figures.size());
  return absl::OkStatus();
}

}  // namespace neuroaction::coordinator::report
