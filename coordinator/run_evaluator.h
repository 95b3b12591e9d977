// The evaluator a run is given, as its command line chose it: threads of this
// process (embedded, the default) or neuroaction-worker processes found
// through a static list, DNS names and registration. One piece shared by
// neuroaction-coordinator and `neuroaction experiment`, so a suite runs on a
// cluster exactly as a single run does.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "common/problem/local/local_evaluator.h"
#include "coordinator/remote_evaluator.h"
#include "coordinator/worker_discovery.h"

namespace neuroaction::coordinator {

struct EvaluationChoice {
  // Threads of this process (>= 1): --local-workers, or one per hardware
  // thread. Embedded, they evaluate; either way they do the process's own
  // work (MORL-PG's training in a suite).
  int local_threads = 1;
  bool distributed = false;
  // Distributed: where workers are found (empty with registration only),
  // the --workers text for the log, timeouts and transport security.
  WorkerSources sources;
  std::string workers_flag;
  RemoteEvaluatorOptions remote;
  double dns_refresh_seconds = 5;
};

class RunEvaluator final : public problem::Evaluator {
 public:
  static absl::StatusOr<std::unique_ptr<RunEvaluator>> Create(const EvaluationChoice& choice,
                                                              const problem::ProblemSpec& problem);

  const problem::ProblemSpec& spec() const override { return chosen().spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override {
    return chosen().Evaluate(decisions, seeds, options);
  }

  // The remote evaluator (for registration, status and stopping); null when
  // embedded.
  RemoteEvaluator* remote() const { return remote_.get(); }
  // "local evaluation on 2 threads", "evaluation on workers (dns:///w:50051)".
  const std::string& description() const { return description_; }

 private:
  RunEvaluator() = default;
  problem::Evaluator& chosen() const;

  std::unique_ptr<problem::LocalEvaluator> local_;
  std::unique_ptr<RemoteEvaluator> remote_;
  std::unique_ptr<WorkerDiscovery> discovery_;  // feeds *remote_; destroyed first
  std::string description_;
};

}  // namespace neuroaction::coordinator
