// The rows of one Evaluate call as work for a changing set of workers.
//
// Pull scheduling: a worker is handed a batch whenever it has a free slot
// (the caller decides when), never a fixed share decided up front, so a fast
// worker simply comes back more often. Batch sizes are guided: a worker gets
// its share of the still-pending rows in proportion to its threads, divided
// by guided_factor, so batches start large (few round trips) and shrink
// towards the end of the generation (the workers finish together). Two
// exceptions: a worker's first batch of a job only fills its threads, so it
// starts as soon as a few vectors have arrived rather than after its whole
// share has crossed the wire (the share follows, queued behind); and a worker
// whose threads all have a row already gets a batch to queue only while a
// row stays pending for every thread of the others, so that the last rows of
// a generation do not wait behind a busy worker while another one idles. A failed
// batch's rows go back to the pending set, ahead of rows never sent. Once
// nothing is pending, a batch that is overdue (straggler_factor times its
// expected time) is duplicated to a worker with a free slot; the first
// answer for a row wins and later ones are ignored, which is safe because
// an evaluation is a pure function of (vector, seeds). Likewise, a worker
// with nothing to do once nothing is pending gets a copy of the batch that
// waits behind the most rows on another worker (the one that would finish
// the generation last); the caller cancels the copy that loses.
//
// Pure bookkeeping: no I/O, no threads, no clock of its own (the caller
// passes `now`). Not thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "common/problem/episode_outcome.h"
#include "coordinator/clock.h"

namespace neuroaction::coordinator {

struct SchedulerOptions {
  // A worker's batch is ceil(pending x its threads / (guided_factor x all
  // live threads)) rows, at least enough to give each of its threads
  // min_episodes_per_thread episodes, at most max_batch_rows.
  double guided_factor = 2.0;
  int min_episodes_per_thread = 1;
  int max_batch_rows = 256;
  // A batch in flight for longer than straggler_factor x its expected time
  // plus straggler_slack_seconds may be duplicated; each row runs in at most
  // max_copies batches at once.
  double straggler_factor = 2.0;
  double straggler_slack_seconds = 0.05;
  int max_copies = 2;
};

// What a worker returned for one row.
struct RowResult {
  Eigen::Vector3d objectives = Eigen::Vector3d::Zero();
  std::vector<problem::EpisodeOutcome> episodes;  // when requested
  std::string evaluated_by;                       // the worker's address
  // Non-empty: the worker could not evaluate this row (its message).
  std::string error;
};

class BatchScheduler {
 public:
  struct Batch {
    uint64_t id = 0;
    std::vector<int64_t> rows;  // increasing
    bool duplicate = false;     // a copy of a straggler's batch, or of one queued behind others
    bool of_queued = false;     // the copy is of a batch waiting behind others, not of a late one
  };

  // `rows` >= 0 rows to evaluate on `episodes_per_row` >= 1 seeds each.
  BatchScheduler(int64_t rows, int episodes_per_row, const SchedulerOptions& options);

  // The next batch for `worker` (its threads, the threads of every worker
  // that can take work right now including it, and its expected seconds per
  // row when nothing else is queued on it, 0 if unknown), or nullopt when
  // there is nothing it should do. `max_rows` caps this batch (e.g. what the
  // worker's message size allows).
  std::optional<Batch> Next(const std::string& worker, int threads, int live_threads, double seconds_per_row,
                            int max_rows, Clock::time_point now);

  // The worker answered `batch_id`; results[k] is for the batch's k-th row.
  // Returns how many rows this answer completed (0 for a late duplicate).
  int64_t Answer(uint64_t batch_id, std::vector<RowResult> results);

  // The batch will not be answered (its worker failed, refused it or was
  // dropped): rows that no other copy is working on become pending again.
  // Returns the number of rows re-queued.
  int64_t Fail(uint64_t batch_id);

  bool done() const { return done_rows_ == rows_; }
  int64_t pending_rows() const { return static_cast<int64_t>(pending_.size()); }
  int64_t done_rows() const { return done_rows_; }
  // Rows of batches in flight on `worker`.
  int64_t rows_in_flight_on(const std::string& worker) const;
  bool in_flight(uint64_t batch_id) const { return batches_.contains(batch_id); }
  // The batch is in flight past its straggler time (a frozen or slow worker).
  bool overdue(uint64_t batch_id, Clock::time_point now) const;
  // The earliest time after `now` at which an in-flight batch becomes a
  // straggler (nullopt: none will, e.g. no estimate yet), so the caller knows
  // when to look again. Batches overdue already need no timer: they are
  // copied as soon as a worker has a free slot.
  std::optional<Clock::time_point> next_straggler_time(Clock::time_point now) const;

  // Valid once done(); results()[i] is row i's.
  const std::vector<RowResult>& results() const { return results_; }

 private:
  struct InFlight {
    std::string worker;
    int worker_threads = 1;
    std::vector<int64_t> rows;
    Clock::time_point sent;
    // When it counts as a straggler; nullopt without an estimate.
    std::optional<Clock::time_point> overdue_at;
  };

  // Rows that give each of `threads` threads min_episodes_per_thread episodes.
  int64_t MinimumRows(int threads) const;
  int BatchSize(int threads, int live_threads, int max_rows) const;
  std::optional<Batch> Duplicate(const std::string& worker, int threads, double seconds_per_row, int max_rows,
                                 Clock::time_point now);
  // The batch of another worker that waits behind the most rows of its own
  // worker (its threads all busy ahead of it), if any row of it can be copied.
  const InFlight* MostQueuedBehind(const std::string& worker) const;
  bool RowCopyable(int64_t row) const;  // not done and in fewer than max_copies batches
  bool Copyable(const InFlight& batch) const;
  Batch Launch(const std::string& worker, int threads, std::vector<int64_t> rows, bool duplicate,
               double seconds_per_row, Clock::time_point now);

  int64_t rows_;
  int episodes_per_row_;
  SchedulerOptions options_;
  // Rows not done and in no batch, in row order. Rows are handed out in
  // increasing order, so a failed batch's rows (sent earlier) come before
  // rows never sent.
  std::set<int64_t> pending_;
  std::vector<int> copies_;    // per row: batches in flight that hold it
  std::vector<bool> done_;
  int64_t done_rows_ = 0;
  std::vector<RowResult> results_;
  std::map<uint64_t, InFlight> batches_;
  std::set<std::string> served_;  // workers given a batch of this job
  uint64_t next_id_ = 1;
};

}  // namespace neuroaction::coordinator
