#include "coordinator/batch_scheduler.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace neuroaction::coordinator {

BatchScheduler::BatchScheduler(int64_t rows, int episodes_per_row, const SchedulerOptions& options)
    : rows_(rows),
      episodes_per_row_(std::max(1, episodes_per_row)),
      options_(options),
      copies_(static_cast<size_t>(rows), 0),
      done_(static_cast<size_t>(rows), false),
      results_(static_cast<size_t>(rows)) {
  for (int64_t row = 0; row < rows; ++row) pending_.insert(pending_.end(), row);
}

int64_t BatchScheduler::MinimumRows(int threads) const {
  return (static_cast<int64_t>(options_.min_episodes_per_thread) * std::max(1, threads) + episodes_per_row_ - 1) /
         episodes_per_row_;
}

int BatchScheduler::BatchSize(int threads, int live_threads, int max_rows) const {
  threads = std::max(1, threads);
  live_threads = std::max(threads, live_threads);
  const double pending = static_cast<double>(pending_.size());
  const int64_t share =
      static_cast<int64_t>(std::ceil(pending * threads / (options_.guided_factor * live_threads)));
  int64_t size = std::max({share, MinimumRows(threads), int64_t{1}});
  size = std::min({size, static_cast<int64_t>(pending_.size()), static_cast<int64_t>(options_.max_batch_rows),
                   static_cast<int64_t>(std::max(1, max_rows))});
  return static_cast<int>(size);
}

std::optional<BatchScheduler::Batch> BatchScheduler::Next(const std::string& worker, int threads, int live_threads,
                                                          double seconds_per_row, int max_rows,
                                                          Clock::time_point now) {
  if (done()) return std::nullopt;
  if (pending_.empty()) return Duplicate(worker, threads, seconds_per_row, max_rows, now);
  int size = BatchSize(threads, live_threads, max_rows);
  const int64_t in_flight = rows_in_flight_on(worker);
  if (in_flight >= std::max(1, threads)) {
    // Every thread of the worker has a row already, so this batch would wait
    // there. That hides the round trip while work is plentiful, but near the
    // end of the job it strands rows on a busy worker while another runs
    // dry: leave a row pending for each thread of the other workers.
    const int64_t spare = static_cast<int64_t>(pending_.size()) - std::max(0, live_threads - threads);
    if (spare <= 0) return std::nullopt;
    size = static_cast<int>(std::min<int64_t>(size, spare));
  } else if (!served_.contains(worker)) {
    // The worker's first batch of the job: rows for its free threads only,
    // so that it starts once a few vectors have arrived, not after the
    // transfer of its whole guided share; that share follows at once, queued
    // behind.
    size = static_cast<int>(std::min<int64_t>(size, std::max<int64_t>(MinimumRows(threads), threads - in_flight)));
  }
  served_.insert(worker);
  std::vector<int64_t> rows;
  rows.reserve(static_cast<size_t>(size));
  while (static_cast<int>(rows.size()) < size) {
    rows.push_back(*pending_.begin());
    pending_.erase(pending_.begin());
  }
  return Launch(worker, threads, std::move(rows), /*duplicate=*/false, seconds_per_row, now);
}

bool BatchScheduler::RowCopyable(int64_t row) const {
  return !done_[static_cast<size_t>(row)] && copies_[static_cast<size_t>(row)] < options_.max_copies;
}

bool BatchScheduler::Copyable(const InFlight& batch) const {
  return std::any_of(batch.rows.begin(), batch.rows.end(), [&](int64_t row) { return RowCopyable(row); });
}

const BatchScheduler::InFlight* BatchScheduler::MostQueuedBehind(const std::string& worker) const {
  // Rows ahead of each batch on its worker: batches_ is in launch order, and
  // a worker runs its batches in the order they came.
  std::map<std::string, int64_t> ahead;
  const InFlight* last = nullptr;
  int64_t most = 0;
  for (const auto& [id, batch] : batches_) {
    int64_t& before = ahead[batch.worker];
    if (batch.worker != worker && before >= batch.worker_threads && before >= most && Copyable(batch)) {
      last = &batch;
      most = before;
    }
    before += static_cast<int64_t>(batch.rows.size());
  }
  return last;
}

std::optional<BatchScheduler::Batch> BatchScheduler::Duplicate(const std::string& worker, int threads,
                                                               double seconds_per_row, int max_rows,
                                                               Clock::time_point now) {
  const InFlight* straggler = nullptr;
  for (const auto& [id, batch] : batches_) {
    if (batch.worker == worker || !batch.overdue_at || *batch.overdue_at > now || !Copyable(batch)) continue;
    if (straggler == nullptr || *batch.overdue_at < *straggler->overdue_at) straggler = &batch;
  }
  bool of_queued = false;
  if (straggler == nullptr && rows_in_flight_on(worker) == 0) {
    straggler = MostQueuedBehind(worker);
    of_queued = true;
  }
  if (straggler == nullptr) return std::nullopt;
  std::vector<int64_t> rows;
  for (int64_t row : straggler->rows) {
    if (static_cast<int>(rows.size()) >= std::max(1, max_rows)) break;
    if (RowCopyable(row)) rows.push_back(row);
  }
  Batch copy = Launch(worker, threads, std::move(rows), /*duplicate=*/true, seconds_per_row, now);
  copy.of_queued = of_queued;
  return copy;
}

BatchScheduler::Batch BatchScheduler::Launch(const std::string& worker, int threads, std::vector<int64_t> rows,
                                             bool duplicate, double seconds_per_row, Clock::time_point now) {
  InFlight flight;
  flight.worker = worker;
  flight.worker_threads = std::max(1, threads);
  flight.sent = now;
  if (seconds_per_row > 0) {
    // Batches on one worker are answered one after another, so this one is
    // expected once the rows already queued there are done too.
    const double queued = static_cast<double>(rows_in_flight_on(worker) + static_cast<int64_t>(rows.size()));
    const double expected = queued * seconds_per_row;
    flight.overdue_at = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                  options_.straggler_factor * expected + options_.straggler_slack_seconds));
  }
  for (int64_t row : rows) ++copies_[static_cast<size_t>(row)];
  flight.rows = rows;
  const uint64_t id = next_id_++;
  batches_.emplace(id, std::move(flight));
  return Batch{id, std::move(rows), duplicate, /*of_queued=*/false};
}

int64_t BatchScheduler::Answer(uint64_t batch_id, std::vector<RowResult> results) {
  auto it = batches_.find(batch_id);
  if (it == batches_.end()) return 0;
  int64_t completed = 0;
  const std::vector<int64_t>& rows = it->second.rows;
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto row = static_cast<size_t>(rows[k]);
    --copies_[row];
    if (done_[row] || k >= results.size()) continue;
    done_[row] = true;
    results_[row] = std::move(results[k]);
    ++completed;
  }
  done_rows_ += completed;
  batches_.erase(it);
  return completed;
}

int64_t BatchScheduler::Fail(uint64_t batch_id) {
  auto it = batches_.find(batch_id);
  if (it == batches_.end()) return 0;
  int64_t requeued = 0;
  for (int64_t row : it->second.rows) {
    const auto index = static_cast<size_t>(row);
    if (--copies_[index] == 0 && !done_[index]) {
      pending_.insert(row);
      ++requeued;
    }
  }
  batches_.erase(it);
  return requeued;
}

bool BatchScheduler::overdue(uint64_t batch_id, Clock::time_point now) const {
  const auto it = batches_.find(batch_id);
  return it != batches_.end() && it->second.overdue_at && *it->second.overdue_at <= now;
}

int64_t BatchScheduler::rows_in_flight_on(const std::string& worker) const {
  int64_t rows = 0;
  for (const auto& [id, batch] : batches_) {
    if (batch.worker == worker) rows += static_cast<int64_t>(batch.rows.size());
  }
  return rows;
}

std::optional<Clock::time_point> BatchScheduler::next_straggler_time(Clock::time_point now) const {
  std::optional<Clock::time_point> earliest;
  for (const auto& [id, batch] : batches_) {
    if (!batch.overdue_at || *batch.overdue_at <= now) continue;
    if (!earliest || *batch.overdue_at < *earliest) earliest = batch.overdue_at;
  }
  return earliest;
}

}  // namespace neuroaction::coordinator
