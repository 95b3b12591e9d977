#include "coordinator/batch_scheduler.h"

#include <chrono>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

using std::chrono::milliseconds;

const Clock::time_point kStart = Clock::time_point{} + std::chrono::hours(1);

std::vector<RowResult> ResultsFor(const BatchScheduler::Batch& batch, const std::string& worker) {
  std::vector<RowResult> results;
  for (int64_t row : batch.rows) {
    RowResult& result = results.emplace_back();
    result.objectives = Eigen::Vector3d(static_cast<double>(row), 0, 0);
    result.evaluated_by = worker;
  }
  return results;
}

TEST(BatchSchedulerTest, OneWorkersBatchesShrinkTowardsTheEndAndCoverEveryRowOnce) {
  SchedulerOptions options;  // guided factor 2
  BatchScheduler scheduler(50, 2, options);
  std::vector<size_t> sizes;
  std::vector<int> seen(50, 0);
  while (!scheduler.done()) {
    std::optional<BatchScheduler::Batch> batch = scheduler.Next("a", 2, 2, 0, 1000, kStart);
    ASSERT_TRUE(batch.has_value());
    EXPECT_FALSE(batch->duplicate);
    sizes.push_back(batch->rows.size());
    for (int64_t row : batch->rows) ++seen[static_cast<size_t>(row)];
    EXPECT_EQ(scheduler.Answer(batch->id, ResultsFor(*batch, "a")), static_cast<int64_t>(batch->rows.size()));
  }
  // The first batch fills the worker's 2 threads, so that it starts after a
  // short transfer; then guided shares of what is pending (48 x 2 / (2 x 2)).
  EXPECT_EQ(sizes, (std::vector<size_t>{2, 24, 12, 6, 3, 2, 1}));
  EXPECT_EQ(seen, std::vector<int>(50, 1));
  for (int64_t row = 0; row < 50; ++row) {
    EXPECT_EQ(scheduler.results()[static_cast<size_t>(row)].objectives(0), static_cast<double>(row));
  }
}

TEST(BatchSchedulerTest, BatchesAreInProportionToThreadsAndFillEachThread) {
  SchedulerOptions options;
  options.min_episodes_per_thread = 2;
  BatchScheduler scheduler(110, 1, options);
  // First batches fill each worker's threads with 2 episodes a thread.
  const BatchScheduler::Batch big = *scheduler.Next("big", 4, 8, 0, 1000, kStart);
  const BatchScheduler::Batch small = *scheduler.Next("small", 1, 8, 0, 1000, kStart);
  EXPECT_EQ(big.rows.size(), 8u);
  EXPECT_EQ(small.rows.size(), 2u);
  scheduler.Answer(big.id, ResultsFor(big, "big"));
  scheduler.Answer(small.id, ResultsFor(small, "small"));
  // Then a 4-thread worker among 8 live threads gets 100 * 4 / (2 * 8) = 25 rows.
  EXPECT_EQ(scheduler.Next("big", 4, 8, 0, 1000, kStart)->rows.size(), 25u);
  // A 1-thread worker gets ceil(75 / 16) = 5.
  EXPECT_EQ(scheduler.Next("small", 1, 8, 0, 1000, kStart)->rows.size(), 5u);
  // Never fewer rows than give each thread 2 episodes, while rows last.
  BatchScheduler few(10, 1, options);
  const BatchScheduler::Batch first = *few.Next("big", 4, 400, 0, 1000, kStart);
  EXPECT_EQ(first.rows.size(), 8u);
  few.Answer(first.id, ResultsFor(first, "big"));
  EXPECT_EQ(few.Next("big", 4, 400, 0, 1000, kStart)->rows.size(), 2u);
  // The caller's cap (message size) wins.
  BatchScheduler capped(100, 1, options);
  EXPECT_EQ(capped.Next("big", 4, 4, 0, 7, kStart)->rows.size(), 7u);
}

TEST(BatchSchedulerTest, ABusyWorkerIsNotQueuedTheRowsAnIdleOneWillNeed) {
  // 2 workers of 1 thread, 4 rows of 2 episodes: each starts on one row.
  BatchScheduler scheduler(4, 2, SchedulerOptions{});
  const BatchScheduler::Batch a1 = *scheduler.Next("a", 1, 2, 0, 1000, kStart);
  const BatchScheduler::Batch b1 = *scheduler.Next("b", 1, 2, 0, 1000, kStart);
  EXPECT_EQ(a1.rows.size(), 1u);
  EXPECT_EQ(b1.rows.size(), 1u);
  // Queued behind a's running row, a row waits; one stays pending for b's thread.
  const BatchScheduler::Batch a2 = *scheduler.Next("a", 1, 2, 0, 1000, kStart);
  EXPECT_EQ(a2.rows.size(), 1u);
  EXPECT_FALSE(scheduler.Next("b", 1, 2, 0, 1000, kStart).has_value())
      << "queueing the last row behind b's running one would strand it there if a finishes first";
  EXPECT_EQ(scheduler.pending_rows(), 1);
  // The last row goes to the first thread that is free.
  scheduler.Answer(a1.id, ResultsFor(a1, "a"));
  EXPECT_FALSE(scheduler.Next("a", 1, 2, 0, 1000, kStart).has_value()) << "a runs its queued row now";
  scheduler.Answer(b1.id, ResultsFor(b1, "b"));
  EXPECT_EQ(scheduler.Next("b", 1, 2, 0, 1000, kStart)->rows.size(), 1u) << "b's thread is free";
  // A worker alone is always queued work: nobody else could take it.
  BatchScheduler alone(4, 2, SchedulerOptions{});
  EXPECT_EQ(alone.Next("a", 1, 1, 0, 1000, kStart)->rows.size(), 1u);
  EXPECT_EQ(alone.Next("a", 1, 1, 0, 1000, kStart)->rows.size(), 2u);
}

TEST(BatchSchedulerTest, AnIdleWorkerGetsACopyOfTheBatchWaitingBehindAnothersRows) {
  // 2 workers of 1 thread, 4 rows: a runs row 0 with row 2 queued behind it.
  BatchScheduler scheduler(4, 2, SchedulerOptions{});
  const BatchScheduler::Batch a1 = *scheduler.Next("a", 1, 2, 0, 1000, kStart);
  const BatchScheduler::Batch b1 = *scheduler.Next("b", 1, 2, 0, 1000, kStart);
  const BatchScheduler::Batch a2 = *scheduler.Next("a", 1, 2, 0, 1000, kStart);
  ASSERT_EQ(a2.rows, std::vector<int64_t>{2});
  scheduler.Answer(b1.id, ResultsFor(b1, "b"));
  const BatchScheduler::Batch b2 = *scheduler.Next("b", 1, 2, 0, 1000, kStart);
  ASSERT_EQ(b2.rows, std::vector<int64_t>{3});
  EXPECT_FALSE(scheduler.Next("b", 1, 2, 0, 1000, kStart).has_value()) << "b is busy: nothing to copy for it";
  scheduler.Answer(b2.id, ResultsFor(b2, "b"));
  // b is idle, nothing is pending, and a's row 2 waits behind its row 0.
  const std::optional<BatchScheduler::Batch> copy = scheduler.Next("b", 1, 2, 0, 1000, kStart);
  ASSERT_TRUE(copy.has_value());
  EXPECT_TRUE(copy->duplicate);
  EXPECT_TRUE(copy->of_queued);
  EXPECT_EQ(copy->rows, std::vector<int64_t>{2});
  EXPECT_FALSE(scheduler.Next("b", 1, 2, 0, 1000, kStart).has_value()) << "row 0 runs on a already";
  EXPECT_EQ(scheduler.Answer(copy->id, ResultsFor(*copy, "b")), 1);
  EXPECT_FALSE(scheduler.overdue(a2.id, kStart)) << "the loser is not late: the caller may cancel it";
  scheduler.Answer(a1.id, ResultsFor(a1, "a"));
  EXPECT_TRUE(scheduler.done());
  EXPECT_EQ(scheduler.results()[2].evaluated_by, "b");
  EXPECT_EQ(scheduler.Answer(a2.id, ResultsFor(a2, "a")), 0);
}

TEST(BatchSchedulerTest, AFailedBatchsRowsAreSentAgainFirst) {
  BatchScheduler scheduler(20, 1, SchedulerOptions{});
  const BatchScheduler::Batch first = *scheduler.Next("a", 1, 2, 0, 1000, kStart);
  const BatchScheduler::Batch second = *scheduler.Next("b", 1, 2, 0, 1000, kStart);
  ASSERT_EQ(first.rows.front(), 0);
  EXPECT_EQ(scheduler.Fail(first.id), static_cast<int64_t>(first.rows.size()));
  const BatchScheduler::Batch retry = *scheduler.Next("b", 1, 1, 0, 1000, kStart);
  EXPECT_EQ(retry.rows.front(), 0) << "the failed rows go out before rows never sent";
  EXPECT_EQ(scheduler.Answer(first.id, ResultsFor(first, "a")), 0) << "a failed batch's late answer is not used";
  scheduler.Answer(second.id, ResultsFor(second, "b"));
  scheduler.Answer(retry.id, ResultsFor(retry, "b"));
  while (!scheduler.done()) {
    const BatchScheduler::Batch batch = *scheduler.Next("b", 1, 1, 0, 1000, kStart);
    scheduler.Answer(batch.id, ResultsFor(batch, "b"));
  }
  for (const RowResult& result : scheduler.results()) EXPECT_EQ(result.evaluated_by, "b");
}

TEST(BatchSchedulerTest, AnOverdueBatchIsCopiedOnceNothingIsPendingAndTheFirstAnswerWins) {
  SchedulerOptions options;
  options.straggler_factor = 2;
  options.straggler_slack_seconds = 0;
  BatchScheduler scheduler(4, 1, options);
  // 4 rows at 1 s per row: expected in 4 s, overdue after 8 s.
  const BatchScheduler::Batch slow = *scheduler.Next("slow", 1000, 1000, 1.0, 4, kStart);
  ASSERT_EQ(slow.rows.size(), 4u);
  EXPECT_FALSE(scheduler.Next("fast", 1, 1, 0.1, 4, kStart + milliseconds(7900)).has_value()) << "not late yet";
  EXPECT_FALSE(scheduler.Next("slow", 1, 1, 1.0, 4, kStart + milliseconds(9000)).has_value())
      << "never copied to its own worker";
  ASSERT_TRUE(scheduler.next_straggler_time(kStart).has_value());
  EXPECT_EQ(*scheduler.next_straggler_time(kStart), kStart + std::chrono::seconds(8));
  EXPECT_FALSE(scheduler.next_straggler_time(kStart + std::chrono::seconds(8)).has_value())
      << "an overdue batch needs no timer, only a free worker";
  const std::optional<BatchScheduler::Batch> copy = scheduler.Next("fast", 1, 1, 0.1, 4, kStart + milliseconds(8100));
  ASSERT_TRUE(copy.has_value());
  EXPECT_TRUE(copy->duplicate);
  EXPECT_EQ(copy->rows, slow.rows);
  EXPECT_FALSE(scheduler.Next("third", 1, 1, 0.1, 4, kStart + milliseconds(20000)).has_value())
      << "at most two copies of a row at once";

  EXPECT_EQ(scheduler.Answer(copy->id, ResultsFor(*copy, "fast")), 4);
  ASSERT_TRUE(scheduler.done());
  EXPECT_EQ(scheduler.Answer(slow.id, ResultsFor(slow, "slow")), 0) << "the late original counts for nothing";
  for (const RowResult& result : scheduler.results()) EXPECT_EQ(result.evaluated_by, "fast");
}

TEST(BatchSchedulerTest, FailingOneCopyKeepsTheRowsWithTheOther) {
  SchedulerOptions options;
  options.straggler_slack_seconds = 0;
  BatchScheduler scheduler(2, 1, options);
  const BatchScheduler::Batch original = *scheduler.Next("a", 1000, 1000, 1.0, 2, kStart);
  const BatchScheduler::Batch copy = *scheduler.Next("b", 1, 1, 1.0, 2, kStart + std::chrono::seconds(60));
  EXPECT_EQ(scheduler.Fail(original.id), 0) << "the copy still works on them";
  EXPECT_EQ(scheduler.pending_rows(), 0);
  EXPECT_EQ(scheduler.Fail(copy.id), 2) << "now nobody does";
  EXPECT_EQ(scheduler.pending_rows(), 2);
  const BatchScheduler::Batch again = *scheduler.Next("c", 1000, 1000, 0, 2, kStart + std::chrono::seconds(61));
  EXPECT_FALSE(again.duplicate);
  EXPECT_EQ(scheduler.Answer(again.id, ResultsFor(again, "c")), 2);
  EXPECT_TRUE(scheduler.done());
}

TEST(BatchSchedulerTest, WithoutAnEstimateNothingIsEverCopied) {
  BatchScheduler scheduler(3, 1, SchedulerOptions{});
  const BatchScheduler::Batch batch = *scheduler.Next("a", 1000, 1000, 0, 3, kStart);
  EXPECT_FALSE(scheduler.next_straggler_time(kStart).has_value());
  EXPECT_FALSE(scheduler.Next("b", 1, 1, 0, 3, kStart + std::chrono::hours(1)).has_value());
  EXPECT_EQ(scheduler.rows_in_flight_on("a"), 3);
  EXPECT_EQ(scheduler.Answer(batch.id, ResultsFor(batch, "a")), 3);
}

TEST(BatchSchedulerTest, AnEmptyJobIsDoneAtOnce) {
  BatchScheduler scheduler(0, 2, SchedulerOptions{});
  EXPECT_TRUE(scheduler.done());
  EXPECT_FALSE(scheduler.Next("a", 1, 1, 0, 10, kStart).has_value());
}

}  // namespace
}  // namespace neuroaction::coordinator
