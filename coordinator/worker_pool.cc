#include "coordinator/worker_pool.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "coordinator/log_text.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

constexpr double kSmoothing = 0.3;  // weight of the newest batch in seconds_per_episode

const char* OriginName(WorkerOrigin origin) {
  switch (origin) {
    case WorkerOrigin::kStatic:
      return "--workers";
    case WorkerOrigin::kDns:
      return "DNS";
    case WorkerOrigin::kRegistered:
      return "registration";
  }
  return "?";
}

}  // namespace

const char* WorkerStateName(const Worker& worker) {
  switch (worker.health) {
    case WorkerHealth::kConnecting:
      return "connecting";
    case WorkerHealth::kReady:
      return worker.batches_in_flight > 0 ? "busy" : "idle";
    case WorkerHealth::kFailed:
      return "failed";
    case WorkerHealth::kDropped:
      return "dropped";
  }
  return "?";
}

Worker* WorkerPool::Mutable(const std::string& address) {
  auto it = workers_.find(address);
  return it == workers_.end() ? nullptr : &it->second;
}

const Worker* WorkerPool::Find(const std::string& address) const {
  auto it = workers_.find(address);
  return it == workers_.end() ? nullptr : &it->second;
}

bool WorkerPool::Add(const std::string& address, WorkerOrigin origin, Clock::time_point now) {
  auto [it, inserted] = workers_.try_emplace(address);
  Worker& worker = it->second;
  const bool revived = !inserted && worker.health == WorkerHealth::kDropped;
  worker.origins |= static_cast<unsigned>(origin);
  if (origin == WorkerOrigin::kRegistered) worker.last_heartbeat = now;
  if (!inserted && !revived) return false;
  worker.address = address;
  worker.health = WorkerHealth::kConnecting;
  worker.consecutive_failures = 0;
  worker.retry_at = now;
  worker.knows_problem = false;
  spdlog::info("worker {}: named by {}, connecting", address, OriginName(origin));
  return true;
}

bool WorkerPool::Remove(const std::string& address, WorkerOrigin origin, const std::string& reason) {
  Worker* worker = Mutable(address);
  if (worker == nullptr || worker->health == WorkerHealth::kDropped) return false;
  worker->origins &= ~static_cast<unsigned>(origin);
  if (worker->origins != 0) return false;
  worker->health = WorkerHealth::kDropped;
  worker->last_error = reason;
  worker->probing = false;
  spdlog::warn("worker {} dropped: {}", address, reason);
  return true;
}

bool WorkerPool::Heartbeat(const std::string& address, Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr || worker->health == WorkerHealth::kDropped ||
      (worker->origins & static_cast<unsigned>(WorkerOrigin::kRegistered)) == 0) {
    return false;
  }
  worker->last_heartbeat = now;
  return true;
}

std::vector<std::string> WorkerPool::ExpireHeartbeats(Clock::time_point now) {
  const double limit = options_.heartbeat_interval_seconds * options_.heartbeat_misses;
  std::vector<std::string> expired;
  for (auto& [address, worker] : workers_) {
    if ((worker.origins & static_cast<unsigned>(WorkerOrigin::kRegistered)) == 0) continue;
    if (worker.health == WorkerHealth::kDropped) continue;
    const double silent = Seconds(now - worker.last_heartbeat);
    if (silent <= limit) continue;
    if (Remove(address, WorkerOrigin::kRegistered,
               absl::StrCat("no heartbeat for ", absl::SixDigits(silent), " s (limit ", limit, " s)"))) {
      expired.push_back(address);
    }
  }
  return expired;
}

std::vector<std::string> WorkerPool::TakeProbes(Clock::time_point now) {
  std::vector<std::string> due;
  for (auto& [address, worker] : workers_) {
    if (worker.probing || worker.retry_at > now) continue;
    if (worker.health != WorkerHealth::kConnecting && worker.health != WorkerHealth::kFailed) continue;
    worker.probing = true;
    due.push_back(address);
  }
  return due;
}

void WorkerPool::ProbeSucceeded(const std::string& address, const std::string& worker_id, int threads,
                                Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr) return;
  worker->probing = false;
  if (worker->health == WorkerHealth::kDropped) return;
  const bool was_failed = worker->health == WorkerHealth::kFailed;
  if (!worker->worker_id.empty() && worker->worker_id != worker_id) {
    // Another process now listens there: it has no cached problem.
    worker->knows_problem = false;
    spdlog::info("worker {}: a new process ({} replaces {})", address, worker_id, worker->worker_id);
  }
  worker->worker_id = worker_id;
  worker->threads = std::max(1, threads);
  worker->health = WorkerHealth::kReady;
  worker->consecutive_failures = 0;
  worker->last_error.clear();
  if (!worker->ever_ready) {
    spdlog::info("worker {} joined: {} ({})", address, Counted(worker->threads, "thread"), worker_id);
  } else if (was_failed) {
    spdlog::info("worker {} is back: {}", address, Counted(worker->threads, "thread"));
  }
  worker->ever_ready = true;
  worker->retry_at = now;
}

double WorkerPool::Backoff(int consecutive_failures) const {
  const double exponent = std::min(consecutive_failures - 1, 30);
  return std::min(options_.max_backoff_seconds, options_.initial_backoff_seconds * std::pow(2.0, exponent));
}

void WorkerPool::MarkFailed(Worker& worker, const std::string& reason, Clock::time_point now) {
  const bool was_failed = worker.health == WorkerHealth::kFailed;
  const bool never_reached = !worker.ever_ready;
  ++worker.consecutive_failures;
  worker.health = WorkerHealth::kFailed;
  worker.last_error = reason;
  worker.retry_at = now + FromSeconds(Backoff(worker.consecutive_failures));
  // One line when a worker goes down or first cannot be reached; its retries
  // stay quiet until it comes back, so a long outage does not flood the log.
  if (!was_failed) {
    spdlog::warn("worker {} {}: {}; trying it again at growing intervals (at most {} s)", worker.address,
                 never_reached ? "not reachable" : "failed", reason, options_.max_backoff_seconds);
  } else {
    spdlog::debug("worker {} still failing: {}", worker.address, reason);
  }
}

void WorkerPool::ProbeFailed(const std::string& address, const std::string& reason, Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr) return;
  worker->probing = false;
  if (worker->health == WorkerHealth::kDropped) return;
  MarkFailed(*worker, reason, now);
}

void WorkerPool::Refuse(const std::string& address, const std::string& reason, Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr || worker->health == WorkerHealth::kDropped) return;
  worker->probing = false;
  ++worker->consecutive_failures;
  if (worker->health != WorkerHealth::kFailed) spdlog::error("worker {} refused: {}", address, reason);
  worker->health = WorkerHealth::kFailed;
  worker->last_error = absl::StrCat("refused: ", reason);
  worker->retry_at = now + FromSeconds(options_.max_backoff_seconds);
}

std::vector<const Worker*> WorkerPool::WithFreeSlots() const {
  std::vector<const Worker*> free;
  for (const auto& [address, worker] : workers_) {
    if (worker.health == WorkerHealth::kReady && worker.batches_in_flight < options_.queue_depth) {
      free.push_back(&worker);
    }
  }
  std::stable_sort(free.begin(), free.end(),
                   [](const Worker* a, const Worker* b) { return a->batches_in_flight < b->batches_in_flight; });
  return free;
}

int WorkerPool::LiveThreads() const {
  int threads = 0;
  for (const auto& [address, worker] : workers_) {
    if (worker.health == WorkerHealth::kReady) threads += worker.threads;
  }
  return threads;
}

void WorkerPool::BatchSent(const std::string& address, int64_t rows) {
  Worker* worker = Mutable(address);
  if (worker == nullptr) return;
  ++worker->batches_in_flight;
  worker->rows_in_flight += rows;
}

void WorkerPool::BatchAnswered(const std::string& address, int64_t rows, int64_t episodes, int64_t used,
                               double seconds, Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr) return;
  --worker->batches_in_flight;
  worker->rows_in_flight -= rows;
  worker->completed += used;
  worker->consecutive_failures = 0;
  if (episodes > 0) {
    const double per_episode = seconds / static_cast<double>(episodes);
    worker->seconds_per_episode = worker->seconds_per_episode == 0
                                      ? per_episode
                                      : (1 - kSmoothing) * worker->seconds_per_episode + kSmoothing * per_episode;
  }
  if (worker->first_answer == Clock::time_point{}) worker->first_answer = now;
  worker->recent_rows.emplace_back(now, rows);
  while (!worker->recent_rows.empty() &&
         Seconds(now - worker->recent_rows.front().first) > options_.rate_window_seconds) {
    worker->recent_rows.pop_front();
  }
}

void WorkerPool::BatchFailed(const std::string& address, int64_t rows, const std::string& reason, bool blameless,
                             Clock::time_point now) {
  Worker* worker = Mutable(address);
  if (worker == nullptr) return;
  --worker->batches_in_flight;
  worker->rows_in_flight -= rows;
  if (blameless) return;
  ++worker->failed;
  // A worker's other calls usually fail with the first: one failure counts.
  if (worker->health == WorkerHealth::kDropped || worker->health == WorkerHealth::kFailed) return;
  MarkFailed(*worker, reason, now);
}

void WorkerPool::SetKnowsProblem(const std::string& address, bool knows) {
  if (Worker* worker = Mutable(address)) worker->knows_problem = knows;
}

std::optional<Clock::time_point> WorkerPool::NextRetry() const {
  std::optional<Clock::time_point> next;
  for (const auto& [address, worker] : workers_) {
    if (worker.probing) continue;
    if (worker.health != WorkerHealth::kConnecting && worker.health != WorkerHealth::kFailed) continue;
    if (!next || worker.retry_at < *next) next = worker.retry_at;
  }
  return next;
}

std::string WorkerPool::DescribeNotReady() const {
  if (workers_.empty()) return "no worker is known yet (none listed, resolved or registered)";
  std::vector<std::string> parts;
  for (const auto& [address, worker] : workers_) {
    std::string part = absl::StrCat(address, " ", WorkerStateName(worker));
    if (!worker.last_error.empty()) absl::StrAppend(&part, " (", worker.last_error, ")");
    parts.push_back(std::move(part));
  }
  return absl::StrCat(workers_.size(), workers_.size() == 1 ? " worker: " : " workers: ", absl::StrJoin(parts, "; "));
}

std::vector<v1::WorkerStatus> WorkerPool::Status(Clock::time_point now) const {
  std::vector<v1::WorkerStatus> statuses;
  for (const auto& [address, worker] : workers_) {
    v1::WorkerStatus& status = statuses.emplace_back();
    status.set_address(address);
    status.set_state(WorkerStateName(worker));
    status.set_threads(worker.threads);
    status.set_in_flight(static_cast<int32_t>(worker.rows_in_flight));
    status.set_completed(worker.completed);
    status.set_failed(worker.failed);
    int64_t rows = 0;
    for (const auto& [when, count] : worker.recent_rows) {
      if (Seconds(now - when) <= options_.rate_window_seconds) rows += count;
    }
    const double window =
        worker.first_answer == Clock::time_point{}
            ? 0.0
            : std::min(options_.rate_window_seconds, Seconds(now - worker.first_answer));
    status.set_evaluations_per_s(window > 0 ? static_cast<double>(rows) / window : 0.0);
  }
  return statuses;
}

}  // namespace neuroaction::coordinator
