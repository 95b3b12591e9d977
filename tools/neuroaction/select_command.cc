// `neuroaction select DIR --knee | --prefer speed=0.7,right_lane=0.3 |
//  --max collision=0 [--on test|train]`: one policy of a stored front, chosen
// without retraining (rules in coordinator/report/front_selection.h). DIR is
// a run directory, or a group of seed-<k> runs or a whole study, whose best
// run (largest hypervolume on the --on set) is used. Prints one JSON line:
//   {"id", "path", "train", "test", "run"}
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "coordinator/report/front_selection.h"
#include "coordinator/report/study_directory.h"
#include "nlohmann/json.hpp"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"

namespace neuroaction::cli {
namespace {

namespace report = coordinator::report;

constexpr char kUsage[] =
    "usage: neuroaction select DIR --knee | --prefer speed=0.7,right_lane=0.3 | --max collision=0 [--on test|train]";

int UsageError(const std::string& message) {
  std::fprintf(stderr, "neuroaction select: %s\n%s\n", message.c_str(), kUsage);
  return 2;
}

nlohmann::ordered_json Row(const Eigen::MatrixXd& front, int id) {
  nlohmann::ordered_json row = nlohmann::ordered_json::array();
  for (Eigen::Index k = 0; k < front.cols(); ++k) row.push_back(front(id, k));
  return row;
}

absl::StatusOr<report::ObjectiveSet> ObjectiveSetFromFlag() {
  const std::string on = absl::GetFlag(FLAGS_on);
  if (on == "test") return report::ObjectiveSet::kTest;
  if (on == "train") return report::ObjectiveSet::kTrain;
  return absl::InvalidArgumentError(absl::StrCat("--on=", on, ": expected test or train"));
}

}  // namespace

int RunSelectCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) return UsageError(absl::StrCat("expected one directory, got ", args.size(), " arguments"));
  report::SelectionRule rule;
  const bool knee = absl::GetFlag(FLAGS_knee);
  const std::string prefer = absl::GetFlag(FLAGS_prefer);
  const std::string max = absl::GetFlag(FLAGS_max);
  if (knee && !prefer.empty()) return UsageError("--knee and --prefer exclude each other");
  if (!knee && prefer.empty() && max.empty()) return UsageError("give --knee, --prefer or --max");
  if (!prefer.empty()) {
    absl::StatusOr<Eigen::VectorXd> weights = report::ParsePreference(prefer);
    if (!weights.ok()) return UsageError(std::string(weights.status().message()));
    rule.kind = report::SelectionRule::Kind::kPrefer;
    rule.weights = *weights;
  }
  if (!max.empty()) {
    absl::StatusOr<std::vector<std::pair<int, double>>> maxima = report::ParseMaxima(max);
    if (!maxima.ok()) return UsageError(std::string(maxima.status().message()));
    rule.maxima = *maxima;
  }
  absl::StatusOr<report::ObjectiveSet> set = ObjectiveSetFromFlag();
  if (!set.ok()) return UsageError(std::string(set.status().message()));

  absl::StatusOr<std::vector<report::StoredRun>> runs = report::LoadRunsUnder(args[0]);
  if (!runs.ok()) {
    std::fprintf(stderr, "neuroaction select: %s\n", std::string(runs.status().message()).c_str());
    return ExitCode(runs.status());
  }
  std::vector<const report::StoredRun*> candidates;
  for (const report::StoredRun& run : *runs) candidates.push_back(&run);
  const report::StoredRun& run = report::BestRun(candidates, *set);
  absl::StatusOr<int> id = report::SelectPolicy(report::RunFront(run, *set), rule);
  if (!id.ok()) {
    std::fprintf(stderr, "neuroaction select: %s: %s\n", run.directory.c_str(), std::string(id.status().message()).c_str());
    return 1;
  }
  const nlohmann::ordered_json line = {
      {"id", *id},
      {"path", report::PolicyPath(run, *id)},
      {"train", Row(run.front_train, *id)},
      {"test", Row(run.front_test, *id)},
      {"run", run.directory},
  };
  std::printf("%s\n", line.dump().c_str());
  return 0;
}

}  // namespace neuroaction::cli
