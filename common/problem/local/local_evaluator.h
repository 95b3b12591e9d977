// Evaluator on a pool of threads in this process (the embedded one-machine
// mode). Each thread owns one simulator, reused for every episode it runs;
// the unit of work is one (decision row, seed) episode, so a batch of 50
// candidates x 2 seeds keeps any number of threads up to 100 busy.
// Evaluate may be called from several threads at once (a worker process's
// concurrent batches): the calls share the pool's threads, and a thread's
// simulator serves one episode at a time whichever call it belongs to.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "common/highway/env.h"
#include "common/problem/evaluator.h"
#include "common/problem/local/thread_pool.h"

namespace neuroaction::problem {

class LocalEvaluator final : public Evaluator {
 public:
  // threads in [1, 1024]; the spec must pass ValidateProblemSpec.
  static absl::StatusOr<std::unique_ptr<LocalEvaluator>> Create(const ProblemSpec& spec, int threads);

  const ProblemSpec& spec() const override { return spec_; }
  int threads() const { return pool_.size(); }

  absl::StatusOr<BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                           const BatchOptions& options) override;

  // Row i on its own seeds, seeds_per_row[i] (one list per row, each
  // non-empty), all rows' episodes in one parallel loop: what a worker does
  // with a batch whose candidates carry different seed lists (such as one
  // candidate's seeds cut into chunks). Row i's result equals Evaluate of
  // that row alone on seeds_per_row[i].
  //
  // `abandon`, when given, is asked every few milliseconds on the calling
  // thread while the episodes run; once it says true no further episode
  // starts and the result is CANCELLED (a worker whose caller gave up on the
  // batch, e.g. because another worker's copy answered first).
  absl::StatusOr<BatchEvaluation> EvaluateEach(const Eigen::MatrixXd& decisions,
                                               std::span<const std::span<const uint64_t>> seeds_per_row,
                                               const BatchOptions& options,
                                               const std::function<bool()>& abandon = nullptr);

 private:
  LocalEvaluator(const ProblemSpec& spec, int threads);

  ProblemSpec spec_;
  std::vector<std::unique_ptr<highway::Env>> envs_;  // one per pool thread
  ThreadPool pool_;
};

}  // namespace neuroaction::problem
