#include "common/service/problem_cache.h"

#include <iterator>
#include <utility>

namespace neuroaction::service {

ProblemCache::ProblemCache(size_t capacity, int threads) : capacity_(capacity < 1 ? 1 : capacity), threads_(threads) {}

std::shared_ptr<const CachedProblem> ProblemCache::Find(const std::string& hash) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if ((*it)->hash == hash) {
      entries_.splice(entries_.begin(), entries_, it);
      return entries_.front();
    }
  }
  return nullptr;
}

absl::StatusOr<std::shared_ptr<const CachedProblem>> ProblemCache::Insert(const std::string& hash,
                                                                          const problem::ProblemSpec& spec,
                                                                          bool* created) {
  *created = false;
  if (std::shared_ptr<const CachedProblem> cached = Find(hash)) return cached;
  // Created outside the lock: it starts threads and simulators.
  absl::StatusOr<std::unique_ptr<problem::LocalEvaluator>> evaluator = problem::LocalEvaluator::Create(spec, threads_);
  if (!evaluator.ok()) return evaluator.status();
  auto entry = std::make_shared<CachedProblem>();
  entry->hash = hash;
  entry->evaluator = *std::move(evaluator);
  // Evaluators leave (joining their threads) after the lock is released:
  // `evicted` and `entry` are destroyed after `lock`.
  std::list<std::shared_ptr<const CachedProblem>> evicted;
  std::lock_guard<std::mutex> lock(mutex_);
  // Another request may have inserted the same problem meanwhile.
  for (const std::shared_ptr<const CachedProblem>& cached : entries_) {
    if (cached->hash == hash) return cached;
  }
  entries_.push_front(entry);
  *created = true;
  while (entries_.size() > capacity_) evicted.splice(evicted.begin(), entries_, std::prev(entries_.end()));
  return entry;
}

}  // namespace neuroaction::service
