// The worker's memory of recent problems: a request may name its problem by
// content hash alone once the worker has seen it. Each cached problem owns
// its LocalEvaluator (threads and one simulator per thread), so repeated
// batches of one experiment reuse them; the least recently used problem
// makes room for a new one.
#pragma once

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "common/problem/local/local_evaluator.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::service {

struct CachedProblem {
  std::string hash;  // problem::ProblemSpecHash(spec)
  std::unique_ptr<problem::LocalEvaluator> evaluator;  // evaluator->spec() is the problem
};

class ProblemCache {
 public:
  // capacity >= 1 problems, each evaluated on `threads` threads.
  ProblemCache(size_t capacity, int threads);

  // The cached problem with this hash (now the most recently used), or null.
  std::shared_ptr<const CachedProblem> Find(const std::string& hash);

  // The problem `spec` (whose hash is `hash`), created and cached unless it
  // already is (`created` says which). Errors: those of LocalEvaluator::Create.
  absl::StatusOr<std::shared_ptr<const CachedProblem>> Insert(const std::string& hash,
                                                              const problem::ProblemSpec& spec, bool* created);

 private:
  const size_t capacity_;
  const int threads_;
  std::mutex mutex_;
  // Most recently used first. An entry evicted while a batch still uses it
  // lives on until that batch lets go of it.
  std::list<std::shared_ptr<const CachedProblem>> entries_;
};

}  // namespace neuroaction::service
