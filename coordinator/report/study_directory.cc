#include "coordinator/report/study_directory.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/match.h"
#include "common/io/json_reader.h"

namespace neuroaction::coordinator::report {
namespace {

namespace fs = std::filesystem;

// k of a "seed-<k>" directory name.
std::optional<int> SeedIndex(const std::string& name) {
  int k = 0;
  if (!absl::StartsWith(name, "seed-") || !absl::SimpleAtoi(name.substr(5), &k) || k < 0) return std::nullopt;
  return k;
}

std::vector<std::string> SubdirectoryNames(const fs::path& directory) {
  std::vector<std::string> names;
  std::error_code error;
  if (!fs::is_directory(directory, error)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, error)) {
    if (entry.is_directory(error)) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The seed-<k> directories of a group, by k.
std::vector<int> SeedIndices(const fs::path& group) {
  std::vector<int> indices;
  for (const std::string& name : SubdirectoryNames(group)) {
    if (std::optional<int> k = SeedIndex(name)) indices.push_back(*k);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

struct ExpectedGroup {
  std::string name;
  bool baseline = false;
  std::vector<int> seeds;
};

absl::StatusOr<std::vector<ExpectedGroup>> ExpectedFromSuite(const fs::path& suite_path) {
  absl::StatusOr<nlohmann::json> parsed = io::ReadJsonFile(suite_path.string());
  if (!parsed.ok()) return parsed.status();
  const nlohmann::json suite = *std::move(parsed);
  if (!suite.is_object() || !suite.contains("runs") || !suite["runs"].is_number_integer() ||
      !suite.contains("algorithms") || !suite["algorithms"].is_array()) {
    return absl::InvalidArgumentError(
        absl::StrCat(suite_path.string(), ": expected an object with \"runs\" (integer) and \"algorithms\" (list)"));
  }
  const int runs = suite["runs"].get<int>();
  std::vector<int> seeds;
  for (int k = 0; k < runs; ++k) seeds.push_back(k);
  std::vector<ExpectedGroup> groups;
  for (const nlohmann::json& entry : suite["algorithms"]) {
    ExpectedGroup group;
    if (entry.is_string()) {
      group.name = entry.get<std::string>();
    } else if (entry.is_object() && entry.contains("name") && entry["name"].is_string()) {
      group.name = entry["name"].get<std::string>();
    } else if (entry.is_object() && entry.contains("algorithm") && entry["algorithm"].is_string()) {
      group.name = entry["algorithm"].get<std::string>();
    } else {
      return absl::InvalidArgumentError(
          absl::StrCat(suite_path.string(), ": algorithms entry ", entry.dump(), " has no name"));
    }
    group.seeds = seeds;
    groups.push_back(group);
  }
  if (suite.contains("baseline") && !suite["baseline"].is_null()) {
    groups.push_back(ExpectedGroup{"morl-pg", true, seeds});
  }
  return groups;
}

std::vector<ExpectedGroup> ExpectedFromDirectories(const fs::path& root) {
  std::vector<ExpectedGroup> groups;
  for (const bool baseline : {false, true}) {
    const fs::path parent = root / (baseline ? "baseline" : "runs");
    for (const std::string& name : SubdirectoryNames(parent)) {
      ExpectedGroup group{name, baseline, SeedIndices(parent / name)};
      if (!group.seeds.empty()) groups.push_back(group);
    }
  }
  return groups;
}

}  // namespace

const char* ObjectiveSetName(ObjectiveSet set) { return set == ObjectiveSet::kTrain ? "train" : "test"; }

double RunHypervolume(const StoredRun& run, ObjectiveSet set) {
  return set == ObjectiveSet::kTrain ? run.hv_train : run.hv_test;
}

const Eigen::MatrixXd& RunFront(const StoredRun& run, ObjectiveSet set) {
  return set == ObjectiveSet::kTrain ? run.front_train : run.front_test;
}

const StoredRun& BestRun(const std::vector<const StoredRun*>& runs, ObjectiveSet set) {
  const StoredRun* best = runs.front();
  for (const StoredRun* run : runs) {
    if (RunHypervolume(*run, set) > RunHypervolume(*best, set)) best = run;
  }
  return *best;
}

absl::StatusOr<Study> LoadStudy(const std::string& directory) {
  const fs::path root(directory);
  std::error_code error;
  if (!fs::is_directory(root, error)) {
    return absl::NotFoundError(absl::StrCat("study directory '", directory, "' does not exist"));
  }
  std::vector<ExpectedGroup> expected;
  if (fs::exists(root / "suite.json", error)) {
    absl::StatusOr<std::vector<ExpectedGroup>> from_suite = ExpectedFromSuite(root / "suite.json");
    if (!from_suite.ok()) return from_suite.status();
    expected = *std::move(from_suite);
  } else {
    expected = ExpectedFromDirectories(root);
  }
  if (expected.empty()) {
    return absl::NotFoundError(absl::StrCat("'", directory, "' holds no runs: expected suite.json or ",
                                            "runs/<algorithm>/seed-<k>/ directories (neuroaction experiment)"));
  }
  Study study;
  study.directory = directory;
  std::vector<std::string> problems;
  for (const ExpectedGroup& expectation : expected) {
    RunGroup group;
    group.name = expectation.name;
    group.baseline = expectation.baseline;
    for (int k : expectation.seeds) {
      const fs::path run_path = root / (expectation.baseline ? "baseline" : "runs") / expectation.name /
                                absl::StrCat("seed-", k);
      absl::StatusOr<StoredRun> run = LoadRun(run_path.string());
      if (!run.ok()) {
        problems.push_back(std::string(run.status().message()));
        continue;
      }
      if (!group.runs.empty() && run->algorithm != group.runs.front().algorithm) {
        problems.push_back(absl::StrCat(run_path.string(), ": algorithm \"", run->algorithm, "\", but ",
                                        group.runs.front().directory, " has \"", group.runs.front().algorithm, "\""));
        continue;
      }
      group.runs.push_back(*std::move(run));
    }
    if (!group.runs.empty()) group.algorithm = group.runs.front().algorithm;
    (expectation.baseline ? study.baselines : study.algorithms).push_back(std::move(group));
  }
  if (!problems.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(problems.size(), " run(s) of '", directory,
                                                      "' missing or incomplete:\n  ", absl::StrJoin(problems, "\n  ")));
  }
  return study;
}

absl::StatusOr<std::vector<StoredRun>> LoadRunsUnder(const std::string& directory) {
  const fs::path root(directory);
  std::error_code error;
  std::vector<StoredRun> runs;
  if (fs::exists(root / "summary.json", error)) {
    absl::StatusOr<StoredRun> run = LoadRun(directory);
    if (!run.ok()) return run.status();
    runs.push_back(*std::move(run));
    return runs;
  }
  const std::vector<int> seeds = SeedIndices(root);
  if (!seeds.empty()) {
    for (int k : seeds) {
      absl::StatusOr<StoredRun> run = LoadRun((root / absl::StrCat("seed-", k)).string());
      if (!run.ok()) return run.status();
      runs.push_back(*std::move(run));
    }
    return runs;
  }
  absl::StatusOr<Study> study = LoadStudy(directory);
  if (!study.ok()) {
    if (study.status().code() == absl::StatusCode::kNotFound) {
      return absl::NotFoundError(absl::StrCat("'", directory, "' is not a run directory (no summary.json), a group ",
                                              "of seed-<k> runs or a study (runs/, baseline/)"));
    }
    return study.status();
  }
  for (std::vector<RunGroup>* groups : {&study->algorithms, &study->baselines}) {
    for (RunGroup& group : *groups) {
      for (StoredRun& run : group.runs) runs.push_back(std::move(run));
    }
  }
  return runs;
}

}  // namespace neuroaction::coordinator::report
