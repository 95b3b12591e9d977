// The runs of a study directory, as `neuroaction experiment` lays them out:
//   DIR/suite.json                      (optional: which runs to expect)
//   DIR/runs/<name>/seed-<k>/           one group per algorithm entry
//   DIR/baseline/<name>/seed-<k>/       the baseline (morl-pg)
// With suite.json, the groups and run counts come from it ("algorithms":
// names or objects with "name"; "runs"; "baseline" present = a morl-pg group)
// and every expected run must be complete. Without it the groups are the
// directories found, each seed-<k> directory a run.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/report/run_directory.h"

namespace neuroaction::coordinator::report {

struct RunGroup {
  std::string name;       // directory name under runs/ or baseline/
  std::string algorithm;  // summary.json "algorithm" of its runs
  bool baseline = false;
  std::vector<StoredRun> runs;  // by k
};

struct Study {
  std::string directory;
  std::vector<RunGroup> algorithms;  // DIR/runs/*
  std::vector<RunGroup> baselines;   // DIR/baseline/*
};

// FailedPrecondition listing every missing or incomplete run by directory
// when any is; NotFound when DIR holds no runs at all.
absl::StatusOr<Study> LoadStudy(const std::string& directory);

// Which objectives of a front a choice is made on: the training seeds' (as
// the algorithm saw them) or the held-out test seeds'.
enum class ObjectiveSet { kTrain, kTest };
const char* ObjectiveSetName(ObjectiveSet set);  // "train" / "test"

double RunHypervolume(const StoredRun& run, ObjectiveSet set);
const Eigen::MatrixXd& RunFront(const StoredRun& run, ObjectiveSet set);

// The run with the largest hypervolume on `set` (ties: the first in order).
// `runs` must not be empty.
const StoredRun& BestRun(const std::vector<const StoredRun*>& runs, ObjectiveSet set);

// `directory` as a source of runs for `select`: a run directory (it holds
// summary.json), a group directory (seed-<k> subdirectories) or a study
// directory (runs/ and baseline/), each complete run once.
absl::StatusOr<std::vector<StoredRun>> LoadRunsUnder(const std::string& directory);

}  // namespace neuroaction::coordinator::report
