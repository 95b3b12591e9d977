#include "coordinator/report/result_tables.h"

#include <map>

#include "absl/strings/str_cat.h"
#include "common/metrics/number_format.h"
#include "common/metrics/rank_sum_test.h"
#include "common/metrics/sample_statistics.h"

namespace neuroaction::coordinator::report {
std::vector<double> Hypervolumes(const RunGroup& group, ObjectiveSet set) {
  std::vector<double> values;
  for (const StoredRun& run : group.runs) values.push_back(RunHypervolume(run, set));
  return values;
}

absl::Status Describe(const std::vector<double>& values, double& median, double& iqr) {
  absl::StatusOr<double> m = metrics::Median(values);
  if (!m.ok()) return m.status();
  absl::StatusOr<double> q = metrics::InterquartileRange(values);
  if (!q.ok()) return q.status();
  median = *m;
  iqr = *q;
  return absl::OkStatus();
}

absl::Status MarkAgainst(const std::vector<double>& values, const std::vector<double>& reference,
                         SetStatistics& statistics) {
  absl::StatusOr<metrics::RankSumTestResult> test = metrics::WilcoxonRankSumTest(values, reference);
  if (!test.ok()) return test.status();
  statistics.p = test->p_value;
  const double centre = static_cast<double>(values.size()) * static_cast<double>(reference.size()) / 2;
  if (test->p_value >= 0.05) {
    statistics.mark = "=";
  } else {
    statistics.mark = test->statistic > centre ? "+" : "-";
  }
  return absl::OkStatus();
}

namespace {

absl::Status FillMarks(const std::vector<const RunGroup*>& groups, ObjectiveSet set,
                       std::vector<SetStatistics*> statistics) {
  size_t best = 0;
  for (size_t g = 0; g < groups.size(); ++g) {
    if (absl::Status s = Describe(Hypervolumes(*groups[g], set), statistics[g]->median, statistics[g]->iqr); !s.ok()) {
      return s;
    }
    if (statistics[g]->median > statistics[best]->median) best = g;
  }
  const std::vector<double> best_values = Hypervolumes(*groups[best], set);
  for (size_t g = 0; g < groups.size(); ++g) {
    if (g == best) {
      statistics[g]->mark = "best";
      continue;
    }
    if (absl::Status s = MarkAgainst(Hypervolumes(*groups[g], set), best_values, *statistics[g]); !s.ok()) return s;
  }
  return absl::OkStatus();
}

std::string Number(double value) { return metrics::FormatNumber(value); }

}  // namespace

std::string DisplayName(const std::string& algorithm) {
  static const std::map<std::string, std::string> kNames = {
      {"nsga2", "NSGA-II"}, {"nsga3", "NSGA-III"}, {"moead", "MOEA/D"},
      {"moeadd", "MOEA/DD"}, {"hype", "HypE"},     {"morl-pg", "MORL-PG"}};
  const auto it = kNames.find(algorithm);
  return it == kNames.end() ? algorithm : it->second;
}

absl::StatusOr<std::vector<Table1Row>> ComputeTable1(const Study& study) {
  std::vector<const RunGroup*> groups;
  for (const RunGroup& group : study.algorithms) {
    if (!group.runs.empty()) groups.push_back(&group);
  }
  if (groups.empty()) return absl::NotFoundError(absl::StrCat(study.directory, ": no algorithm runs under runs/"));
  std::vector<Table1Row> rows(groups.size());
  std::vector<SetStatistics*> train, test;
  for (size_t g = 0; g < groups.size(); ++g) {
    rows[g].algorithm = groups[g]->name;
    rows[g].display = groups[g]->name == groups[g]->algorithm ? DisplayName(groups[g]->algorithm) : groups[g]->name;
    rows[g].runs = static_cast<int>(groups[g]->runs.size());
    train.push_back(&rows[g].train);
    test.push_back(&rows[g].test);
  }
  if (absl::Status s = FillMarks(groups, ObjectiveSet::kTrain, train); !s.ok()) return s;
  if (absl::Status s = FillMarks(groups, ObjectiveSet::kTest, test); !s.ok()) return s;
  return rows;
}

absl::StatusOr<std::vector<Table2Row>> ComputeTable2(const Study& study) {
  std::vector<const RunGroup*> groups;
  for (const RunGroup& group : study.algorithms) {
    if (group.algorithm == "nsga2" && !group.runs.empty()) groups.push_back(&group);
  }
  for (const RunGroup& group : study.baselines) {
    if (!group.runs.empty()) groups.push_back(&group);
  }
  std::vector<Table2Row> rows;
  for (const RunGroup* group : groups) {
    Table2Row row;
    row.method = group->name;
    row.display = group->name == group->algorithm ? DisplayName(group->algorithm) : group->name;
    row.runs = static_cast<int>(group->runs.size());
    if (absl::Status s = Describe(Hypervolumes(*group, ObjectiveSet::kTrain), row.median_train, row.iqr_train); !s.ok()) {
      return s;
    }
    if (absl::Status s = Describe(Hypervolumes(*group, ObjectiveSet::kTest), row.median_test, row.iqr_test); !s.ok()) {
      return s;
    }
    row.cv_train = row.median_train != 0 ? row.iqr_train / row.median_train : 0;
    row.cv_test = row.median_test != 0 ? row.iqr_test / row.median_test : 0;
    std::vector<double> episodes;
    for (const StoredRun& run : group->runs) episodes.push_back(static_cast<double>(run.training_episodes));
    absl::StatusOr<double> median_episodes = metrics::Median(episodes);
    if (!median_episodes.ok()) return median_episodes.status();
    row.episodes = *median_episodes;
    rows.push_back(row);
  }
  return rows;
}

std::string Table1Csv(const std::vector<Table1Row>& rows) {
  std::string csv = absl::StrCat(kTable1Header, "\n");
  for (const Table1Row& row : rows) {
    absl::StrAppend(&csv, row.algorithm, ",", row.runs);
    for (const SetStatistics* s : {&row.train, &row.test}) {
      absl::StrAppend(&csv, ",", Number(s->median), ",", Number(s->iqr), ",", s->mark == "best" ? "" : Number(s->p),
                      ",", s->mark);
    }
    csv += "\n";
  }
  return csv;
}

std::string Table2Csv(const std::vector<Table2Row>& rows) {
  std::string csv = absl::StrCat(kTable2Header, "\n");
  for (const Table2Row& row : rows) {
    absl::StrAppend(&csv, row.method, ",", row.runs, ",", Number(row.median_train), ",", Number(row.iqr_train), ",",
                    Number(row.cv_train), ",", Number(row.median_test), ",", Number(row.iqr_test), ",",
                    Number(row.cv_test), ",", Number(row.episodes), "\n");
  }
  return csv;
}

}  // namespace neuroaction::coordinator::report
