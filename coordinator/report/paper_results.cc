#include "coordinator/report/paper_results.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace neuroaction::coordinator::report {
namespace {

// The order of `names` by descending value (stable for ties).
std::vector<std::string> Order(std::vector<std::pair<std::string, double>> items) {
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> names;
  for (const auto& [name, unused] : items) names.push_back(DisplayName(name));
  return names;
}

std::string Ordinal(int rank) {
  static const char* kNames[] = {"1st", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th", "9th", "10th"};
  return rank >= 1 && rank <= 10 ? kNames[rank - 1] : absl::StrCat(rank, "th");
}

std::string OrderingSentence(const std::vector<Table1Row>& rows, ObjectiveSet set) {
  const char* where = set == ObjectiveSet::kTrain ? "training seeds" : "held-out test seeds";
  std::vector<std::pair<std::string, double>> ours, theirs;
  for (const Table1Row& row : rows) {
    const std::optional<PaperTable1Row> paper = PaperTable1For(row.algorithm);
    if (!paper) continue;
    ours.emplace_back(row.algorithm, set == ObjectiveSet::kTrain ? row.train.median : row.test.median);
    theirs.emplace_back(row.algorithm, paper->median_hv);
  }
  if (ours.size() < 2) {
    return absl::StrCat("On ", where, " fewer than two of the paper's algorithms were run, so there is no ordering to "
                        "compare with the paper's.");
  }
  const std::vector<std::string> our_order = Order(ours);
  const std::vector<std::string> their_order = Order(theirs);
  if (our_order == their_order) {
    return absl::StrCat("On ", where, " our ordering by median HV, ", absl::StrJoin(our_order, " > "),
                        ", is the paper's.");
  }
  std::vector<std::string> moved;
  for (size_t i = 0; i < our_order.size(); ++i) {
    const size_t j = static_cast<size_t>(std::find(their_order.begin(), their_order.end(), our_order[i]) -
                                         their_order.begin());
    if (i != j) {
      moved.push_back(absl::StrCat(our_order[i], " is ", Ordinal(static_cast<int>(i) + 1), " here and ",
                                   Ordinal(static_cast<int>(j) + 1), " in the paper"));
    }
  }
  return absl::StrCat("On ", where, " our ordering by median HV differs from the paper's: ours is ",
                      absl::StrJoin(our_order, " > "), ", the paper's ", absl::StrJoin(their_order, " > "), " (",
                      absl::StrJoin(moved, "; "), ").");
}

std::string MarkSentence(const std::vector<Table1Row>& rows, ObjectiveSet set) {
  std::vector<std::string> differences;
  for (const Table1Row& row : rows) {
    const std::optional<PaperTable1Row> paper = PaperTable1For(row.algorithm);
    if (!paper) continue;
    const std::string& ours = set == ObjectiveSet::kTrain ? row.train.mark : row.test.mark;
    if (ours != paper->mark) {
      differences.push_back(absl::StrCat(DisplayName(row.algorithm), " is marked \"", ours, "\" here and \"",
                                         paper->mark, "\" in the paper"));
    }
  }
  if (differences.empty()) return "";
  const char* where = set == ObjectiveSet::kTrain ? "training" : "test";
  return absl::StrCat("Wilcoxon marks on ", where, " seeds differ from the paper's: ", absl::StrJoin(differences, "; "),
                      ".");
}

}  // namespace

const std::vector<PaperTable1Row>& PaperTable1() {
  static const std::vector<PaperTable1Row> kRows = {
      {"nsga2", 1.1201e5, "best", 1.65e4}, {"nsga3", 1.0253e5, "=", 9.59e3}, {"moeadd", 7.6506e4, "-", 1.53e4},
      {"hype", 9.8542e4, "=", 1.19e4},     {"moead", 8.8373e4, "-", 1.69e4},
  };
  return kRows;
}

std::optional<PaperTable1Row> PaperTable1For(const std::string& algorithm) {
  for (const PaperTable1Row& row : PaperTable1()) {
    if (row.algorithm == algorithm) return row;
  }
  return std::nullopt;
}

const std::vector<PaperTable2Row>& PaperTable2() {
  static const std::vector<PaperTable2Row> kRows = {
      {"nsga2", 1.1201e5, 1.65e4, 0.15},
      {"morl-pg", std::nullopt, std::nullopt, 0.25},
  };
  return kRows;
}

std::optional<PaperTable2Row> PaperTable2For(const std::string& method) {
  for (const PaperTable2Row& row : PaperTable2()) {
    if (row.method == method) return row;
  }
  return std::nullopt;
}

std::vector<std::string> CompareTable1WithPaper(const std::vector<Table1Row>& rows) {
  std::vector<std::string> sentences;
  for (ObjectiveSet set : {ObjectiveSet::kTrain, ObjectiveSet::kTest}) {
    sentences.push_back(OrderingSentence(rows, set));
    if (std::string marks = MarkSentence(rows, set); !marks.empty()) sentences.push_back(marks);
  }
  return sentences;
}

std::vector<std::string> CompareTable2WithPaper(const std::vector<Table2Row>& rows) {
  const Table2Row* nsga2 = nullptr;
  const Table2Row* baseline = nullptr;
  for (const Table2Row& row : rows) {
    if (row.method == "nsga2" && !nsga2) nsga2 = &row;
    if (row.method == "morl-pg" && !baseline) baseline = &row;
  }
  if (!nsga2 || !baseline) {
    return {"Table 2 needs both an nsga2 group and the morl-pg baseline; this study lacks one, so it is not compared "
            "with the paper."};
  }
  std::vector<std::string> sentences;
  for (ObjectiveSet set : {ObjectiveSet::kTrain, ObjectiveSet::kTest}) {
    const bool train = set == ObjectiveSet::kTrain;
    const double a = train ? nsga2->median_train : nsga2->median_test;
    const double b = train ? baseline->median_train : baseline->median_test;
    const double cv_a = train ? nsga2->cv_train : nsga2->cv_test;
    const double cv_b = train ? baseline->cv_train : baseline->cv_test;
    const char* where = train ? "training" : "test";
    std::string sentence;
    if (a > b) {
      sentence = absl::StrFormat("On %s seeds NSGA-II's median HV (%.4g) is above MORL-PG's (%.4g), as in the paper",
                                 where, a, b);
    } else {
      sentence = absl::StrFormat(
          "On %s seeds our ordering differs from the paper's: MORL-PG's median HV (%.4g) is not below NSGA-II's "
          "(%.4g)",
          where, b, a);
    }
    if (cv_a < cv_b) {
      absl::StrAppend(&sentence, absl::StrFormat("; NSGA-II is also the more stable (CV %.2f vs %.2f; paper 0.15 vs 0.25).",
                                                 cv_a, cv_b));
    } else {
      absl::StrAppend(&sentence, absl::StrFormat("; unlike the paper, NSGA-II's CV (%.2f) is not below MORL-PG's "
                                                 "(%.2f; paper 0.15 vs 0.25).",
                                                 cv_a, cv_b));
    }
    sentences.push_back(sentence);
  }
  return sentences;
}

}  // namespace neuroaction::coordinator::report
