// An Evaluator that passes batches on to another until Interrupt(reason) is
// called: the batch in progress still finishes (so the generation it
// belongs to completes and is checkpointed), every later batch fails with
// Cancelled(reason). This is how SIGTERM ends an embedded run cleanly
// between two generations. Interrupt may be called from any thread.
#pragma once

#include <mutex>
#include <string>

#include "common/problem/evaluator.h"

namespace neuroaction::coordinator {

class InterruptibleEvaluator final : public problem::Evaluator {
 public:
  explicit InterruptibleEvaluator(problem::Evaluator& inner) : inner_(inner) {}

  const problem::ProblemSpec& spec() const override { return inner_.spec(); }
  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions& options) override;

  void Interrupt(const std::string& reason);
  bool interrupted() const;

 private:
  problem::Evaluator& inner_;
  mutable std::mutex mu_;
  std::string reason_;  // empty: not interrupted
};

}  // namespace neuroaction::coordinator
