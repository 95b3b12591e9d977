// Runs a suite (suite_config.h) into one directory, a contract for scripts
// and for `neuroaction report`:
//   DIR/suite.json                      the resolved suite (ResolvedSuiteJson)
//   DIR/runs/<name>/seed-<k>/           run k (0-based) of each algorithm, an
//                                       ordinary run directory (experiment_output.h)
//   DIR/baseline/morl-pg/seed-<k>/      run k of the baseline, the same files
//                                       (summary.json with its "baseline" block)
// Runs go in order of k, and within k the algorithms in suite order, then the
// baseline, so an interrupted suite holds whole rounds of runs. A run whose
// summary.json exists is complete (it is written last) and is kept and
// skipped if its "config" (and, for the baseline, its settings) are the ones
// the suite asks for; if they differ the suite stops with an error instead
// of mixing studies. A DIR/suite.json describing another suite is an error
// too. Runs evaluate through whatever evaluators `make_evaluator` returns,
// so the same suite runs on local threads or on a cluster.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "coordinator/suite_config.h"

namespace neuroaction::coordinator {

// An evaluator for runs of `spec` (the baseline's differs from the MOEAs').
using EvaluatorFactory =
    std::function<absl::StatusOr<std::unique_ptr<problem::Evaluator>>(const problem::ProblemSpec& spec)>;

// One finished (or skipped) run.
struct SuiteProgress {
  int finished = 0;  // runs done so far, this one included
  int total = 0;     // runs in the suite
  std::string run;   // its directory relative to DIR, e.g. "runs/nsga2/seed-0"
  bool skipped = false;  // complete from an earlier invocation
  double hv_train = 0;
  double hv_test = 0;
  int front_size = 0;
  double run_seconds = 0;      // this run's wall time (0 when skipped)
  double elapsed_seconds = 0;  // since RunSuite started
  // Remaining runs times the mean wall time of the runs executed so far in
  // this invocation (a baseline run counts as one run); 0 when none remain.
  double eta_seconds = 0;
};

// "runs/<name>/seed-<k>" and "baseline/morl-pg/seed-<k>".
std::string SuiteRunDirectory(const SuiteAlgorithm& algorithm, int run);
std::string SuiteBaselineDirectory(int run);

struct SuiteOptions {
  EvaluatorFactory make_evaluator;
  int training_threads = 1;  // MORL-PG learners trained in parallel
  std::function<void(const SuiteProgress&)> on_progress;  // may be empty
};

// Runs every missing run of `suite` into `directory` (created if needed).
absl::Status RunSuite(const Suite& suite, const std::string& directory, const SuiteOptions& options);

}  // namespace neuroaction::coordinator
