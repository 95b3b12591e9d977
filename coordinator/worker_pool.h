// The workers the coordinator knows, wherever they came from (the --workers
// list, a DNS name, self-registration), and what it knows of each: health,
// threads, work in flight, counters and speed. It decides who may be given a
// batch and when a failed worker is tried again (exponential backoff), and
// logs every change of a worker's state with the reason.
//
// A worker's life: connecting (not yet answered GetInfo) -> ready (idle or
// busy) -> failed (a call or probe failed; probed again after the backoff,
// ready once it answers) -> dropped (every source that named it is gone: no
// longer in DNS, heartbeats stopped). A worker named again after being
// dropped starts over as connecting.
//
// Pure bookkeeping: no I/O, no threads, no clock of its own. Not thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coordinator/clock.h"
#include "proto/v1/coordinator.pb.h"

namespace neuroaction::coordinator {

// Where a worker's address came from (a worker may have several).
enum class WorkerOrigin : unsigned { kStatic = 1, kDns = 2, kRegistered = 4 };

enum class WorkerHealth { kConnecting, kReady, kFailed, kDropped };

struct PoolOptions {
  // Batches in flight per worker: one running, one waiting on the worker so
  // that it never idles for a round trip.
  int queue_depth = 2;
  double initial_backoff_seconds = 0.25;
  double max_backoff_seconds = 5;
  // evaluations_per_s is measured over this window.
  double rate_window_seconds = 10;
  // A registered worker silent for heartbeat_misses intervals is dropped.
  double heartbeat_interval_seconds = 2;
  int heartbeat_misses = 3;
};

struct Worker {
  std::string address;
  unsigned origins = 0;  // WorkerOrigin bits
  WorkerHealth health = WorkerHealth::kConnecting;
  bool ever_ready = false;
  std::string worker_id;
  int threads = 0;
  int batches_in_flight = 0;  // calls of any Evaluate, including late ones
  int64_t rows_in_flight = 0;
  int64_t completed = 0;  // rows whose answer was used
  int64_t failed = 0;     // batches that failed and were re-sent
  int consecutive_failures = 0;
  Clock::time_point retry_at{};
  bool probing = false;
  // The worker has been sent the problem (it caches it by hash).
  bool knows_problem = false;
  std::string last_error;
  // Round-trip seconds per episode, smoothed over answered batches (0: none
  // yet). Per episode, not per row: a training row has 2 episodes, a test
  // re-evaluation's row (or chunk of one) many more.
  double seconds_per_episode = 0;
  std::deque<std::pair<Clock::time_point, int64_t>> recent_rows;  // for evaluations_per_s
  Clock::time_point first_answer{};
  Clock::time_point last_heartbeat{};
};

class WorkerPool {
 public:
  explicit WorkerPool(const PoolOptions& options) : options_(options) {}

  const PoolOptions& options() const { return options_; }

  // `origin` names `address`. True when the worker is new or was dropped and
  // must now be probed.
  bool Add(const std::string& address, WorkerOrigin origin, Clock::time_point now);
  // `origin` no longer names `address`; once no origin does, the worker is
  // dropped for `reason`. True when it was dropped now.
  bool Remove(const std::string& address, WorkerOrigin origin, const std::string& reason);

  // A registered worker's heartbeat; false when the pool does not know the
  // address as registered (it should register again). Workers are known by
  // address: a new process at the same address is noticed by its worker id
  // at the next probe.
  bool Heartbeat(const std::string& address, Clock::time_point now);
  // Drops registered workers whose heartbeats stopped; returns their addresses.
  std::vector<std::string> ExpireHeartbeats(Clock::time_point now);

  // Workers to probe now (new, or failed and past their backoff); they are
  // marked as being probed.
  std::vector<std::string> TakeProbes(Clock::time_point now);
  void ProbeSucceeded(const std::string& address, const std::string& worker_id, int threads, Clock::time_point now);
  void ProbeFailed(const std::string& address, const std::string& reason, Clock::time_point now);

  // Ready workers with a free batch slot, the least loaded first.
  std::vector<const Worker*> WithFreeSlots() const;
  // Threads of every ready worker.
  int LiveThreads() const;
  bool AnyReady() const { return LiveThreads() > 0; }

  void BatchSent(const std::string& address, int64_t rows);
  // `used` of the batch's `rows` rows (of `episodes` episodes in all) were
  // first answers.
  void BatchAnswered(const std::string& address, int64_t rows, int64_t episodes, int64_t used, double seconds,
                     Clock::time_point now);
  // The batch failed; the worker is marked failed (retried after a backoff)
  // unless `blameless` (we cancelled the call, or it only lacked the problem).
  void BatchFailed(const std::string& address, int64_t rows, const std::string& reason, bool blameless,
                   Clock::time_point now);
  // The worker answers but cannot serve this run (another protocol version
  // or problem): failed, tried again only after the longest backoff.
  void Refuse(const std::string& address, const std::string& reason, Clock::time_point now);
  void SetKnowsProblem(const std::string& address, bool knows);

  const Worker* Find(const std::string& address) const;
  // When the next failed worker is due for a probe.
  std::optional<Clock::time_point> NextRetry() const;
  // One line on why no worker is ready ("2 workers: a:1 failed (...), ...").
  std::string DescribeNotReady() const;

  // Every worker the run has known, in address order.
  std::vector<v1::WorkerStatus> Status(Clock::time_point now) const;

 private:
  Worker* Mutable(const std::string& address);
  void MarkFailed(Worker& worker, const std::string& reason, Clock::time_point now);
  double Backoff(int consecutive_failures) const;

  PoolOptions options_;
  std::map<std::string, Worker> workers_;
};

// "idle", "busy", "connecting", "failed" or "dropped".
const char* WorkerStateName(const Worker& worker);

}  // namespace neuroaction::coordinator
