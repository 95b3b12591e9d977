#include "coordinator/run_evaluator.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace neuroaction::coordinator {

absl::StatusOr<std::unique_ptr<RunEvaluator>> RunEvaluator::Create(const EvaluationChoice& choice,
                                                                  const problem::ProblemSpec& problem) {
  std::unique_ptr<RunEvaluator> evaluator(new RunEvaluator());
  if (!choice.distributed) {
    absl::StatusOr<std::unique_ptr<problem::LocalEvaluator>> local =
        problem::LocalEvaluator::Create(problem, choice.local_threads);
    if (!local.ok()) return local.status();
    evaluator->local_ = *std::move(local);
    evaluator->description_ = absl::StrCat("local evaluation on ", choice.local_threads, " threads");
    return evaluator;
  }
  absl::StatusOr<std::unique_ptr<RemoteEvaluator>> remote = RemoteEvaluator::Create(problem, choice.remote);
  if (!remote.ok()) return remote.status();
  evaluator->remote_ = *std::move(remote);
  evaluator->discovery_ =
      std::make_unique<WorkerDiscovery>(choice.sources, *evaluator->remote_, choice.dns_refresh_seconds);
  evaluator->description_ = absl::StrCat("evaluation on workers (", choice.workers_flag, ")");
  return evaluator;
}

problem::Evaluator& RunEvaluator::chosen() const {
  if (remote_ != nullptr) return *remote_;
  return *local_;
}

}  // namespace neuroaction::coordinator
