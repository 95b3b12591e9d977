#include "coordinator/interruptible_evaluator.h"

namespace neuroaction::coordinator {

absl::StatusOr<problem::BatchEvaluation> InterruptibleEvaluator::Evaluate(const Eigen::MatrixXd& decisions,
                                                                          std::span<const uint64_t> seeds,
                                                                          const problem::BatchOptions& options) {
  {
    std::lock_guard lock(mu_);
    if (!reason_.empty()) return absl::CancelledError(reason_);
  }
  return inner_.Evaluate(decisions, seeds, options);
}

void InterruptibleEvaluator::Interrupt(const std::string& reason) {
  std::lock_guard lock(mu_);
  if (reason_.empty()) reason_ = reason.empty() ? "interrupted" : reason;
}

bool InterruptibleEvaluator::interrupted() const {
  std::lock_guard lock(mu_);
  return !reason_.empty();
}

}  // namespace neuroaction::coordinator
