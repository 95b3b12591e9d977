#include "coordinator/worker_pool.h"

#include <chrono>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

const Clock::time_point kStart = Clock::time_point{} + std::chrono::hours(1);

std::string StateOf(const WorkerPool& pool, const std::string& address) {
  const Worker* worker = pool.Find(address);
  return worker == nullptr ? "unknown" : WorkerStateName(*worker);
}

TEST(WorkerPoolTest, AWorkerIsUsedOnlyOnceItAnsweredItsProbe) {
  WorkerPool pool(PoolOptions{});
  EXPECT_TRUE(pool.Add("a:1", WorkerOrigin::kStatic, kStart));
  EXPECT_FALSE(pool.Add("a:1", WorkerOrigin::kDns, kStart)) << "known already";
  EXPECT_EQ(StateOf(pool, "a:1"), "connecting");
  EXPECT_FALSE(pool.AnyReady());
  EXPECT_TRUE(pool.WithFreeSlots().empty());
  EXPECT_EQ(pool.TakeProbes(kStart), std::vector<std::string>{"a:1"});
  EXPECT_TRUE(pool.TakeProbes(kStart).empty()) << "one probe at a time";
  pool.ProbeSucceeded("a:1", "host:12:1", 3, kStart);
  EXPECT_EQ(StateOf(pool, "a:1"), "idle");
  EXPECT_EQ(pool.LiveThreads(), 3);
  ASSERT_EQ(pool.WithFreeSlots().size(), 1u);
}

TEST(WorkerPoolTest, InFlightIsCappedByTheQueueDepthAndCounted) {
  PoolOptions options;
  options.queue_depth = 2;
  WorkerPool pool(options);
  pool.Add("a:1", WorkerOrigin::kStatic, kStart);
  pool.TakeProbes(kStart);
  pool.ProbeSucceeded("a:1", "id", 2, kStart);
  pool.BatchSent("a:1", 5);
  EXPECT_EQ(StateOf(pool, "a:1"), "busy");
  pool.BatchSent("a:1", 3);
  EXPECT_TRUE(pool.WithFreeSlots().empty());
  pool.BatchAnswered("a:1", 5, 10, 4, 0.5, kStart + seconds(1));
  ASSERT_EQ(pool.WithFreeSlots().size(), 1u);
  EXPECT_DOUBLE_EQ(pool.Find("a:1")->seconds_per_episode, 0.05);
  const std::vector<v1::WorkerStatus> status = pool.Status(kStart + seconds(2));
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].address(), "a:1");
  EXPECT_EQ(status[0].state(), "busy");
  EXPECT_EQ(status[0].threads(), 2);
  EXPECT_EQ(status[0].in_flight(), 3);
  EXPECT_EQ(status[0].completed(), 4) << "only first answers count";
  EXPECT_EQ(status[0].failed(), 0);
  EXPECT_DOUBLE_EQ(status[0].evaluations_per_s(), 5.0) << "5 rows in the 1 s since its first answer";
}

TEST(WorkerPoolTest, AFailedWorkerIsProbedAgainWithGrowingBackoffAndComesBack) {
  PoolOptions options;
  options.initial_backoff_seconds = 0.5;
  options.max_backoff_seconds = 2;
  WorkerPool pool(options);
  pool.Add("a:1", WorkerOrigin::kStatic, kStart);
  pool.TakeProbes(kStart);
  pool.ProbeSucceeded("a:1", "id", 1, kStart);
  pool.BatchSent("a:1", 4);
  pool.BatchFailed("a:1", 4, "DEADLINE_EXCEEDED", /*blameless=*/false, kStart);
  EXPECT_EQ(StateOf(pool, "a:1"), "failed");
  EXPECT_FALSE(pool.AnyReady());
  EXPECT_EQ(pool.Status(kStart)[0].failed(), 1);
  EXPECT_EQ(pool.Status(kStart)[0].in_flight(), 0);
  EXPECT_TRUE(pool.TakeProbes(kStart + milliseconds(400)).empty());
  ASSERT_EQ(pool.TakeProbes(kStart + milliseconds(500)).size(), 1u);
  pool.ProbeFailed("a:1", "UNAVAILABLE", kStart + milliseconds(500));
  // Second failure in a row: 1 s.
  EXPECT_EQ(*pool.NextRetry(), kStart + milliseconds(1500));
  ASSERT_EQ(pool.TakeProbes(kStart + milliseconds(1500)).size(), 1u);
  pool.ProbeFailed("a:1", "UNAVAILABLE", kStart + milliseconds(1500));
  ASSERT_EQ(pool.TakeProbes(kStart + milliseconds(3500)).size(), 1u);
  pool.ProbeFailed("a:1", "UNAVAILABLE", kStart + milliseconds(3500));
  EXPECT_EQ(*pool.NextRetry(), kStart + milliseconds(5500)) << "capped at the longest backoff";
  pool.TakeProbes(kStart + milliseconds(5500));
  pool.ProbeSucceeded("a:1", "id", 1, kStart + milliseconds(5500));
  EXPECT_EQ(StateOf(pool, "a:1"), "idle");
  EXPECT_NE(pool.DescribeNotReady().find("a:1 idle"), std::string::npos);
}

TEST(WorkerPoolTest, ACancelledCallIsNotTheWorkersFault) {
  WorkerPool pool(PoolOptions{});
  pool.Add("a:1", WorkerOrigin::kStatic, kStart);
  pool.TakeProbes(kStart);
  pool.ProbeSucceeded("a:1", "id", 1, kStart);
  pool.BatchSent("a:1", 2);
  pool.BatchFailed("a:1", 2, "CANCELLED", /*blameless=*/true, kStart);
  EXPECT_EQ(StateOf(pool, "a:1"), "idle");
  EXPECT_EQ(pool.Status(kStart)[0].failed(), 0);
}

TEST(WorkerPoolTest, RegisteredWorkersWithoutHeartbeatsAreDroppedStaticOnesNever) {
  PoolOptions options;
  options.heartbeat_interval_seconds = 1;
  options.heartbeat_misses = 3;
  WorkerPool pool(options);
  pool.Add("reg:1", WorkerOrigin::kRegistered, kStart);
  pool.Add("both:1", WorkerOrigin::kRegistered, kStart);
  pool.Add("both:1", WorkerOrigin::kStatic, kStart);
  EXPECT_TRUE(pool.Heartbeat("reg:1", kStart + seconds(2)));
  EXPECT_FALSE(pool.Heartbeat("stranger:1", kStart)) << "never registered: register first";
  EXPECT_TRUE(pool.ExpireHeartbeats(kStart + seconds(4)).empty());
  EXPECT_EQ(pool.ExpireHeartbeats(kStart + milliseconds(5100)), std::vector<std::string>{"reg:1"});
  EXPECT_EQ(StateOf(pool, "reg:1"), "dropped");
  EXPECT_EQ(StateOf(pool, "both:1"), "connecting") << "still in the static list";
  EXPECT_FALSE(pool.Heartbeat("reg:1", kStart + seconds(6))) << "dropped: must register again";
  EXPECT_TRUE(pool.Add("reg:1", WorkerOrigin::kRegistered, kStart + seconds(7))) << "a dropped worker may come back";
  EXPECT_EQ(StateOf(pool, "reg:1"), "connecting");
}

TEST(WorkerPoolTest, AWorkerNamedOnlyByDnsIsDroppedWhenTheNameNoLongerListsIt) {
  WorkerPool pool(PoolOptions{});
  pool.Add("10.0.0.1:5", WorkerOrigin::kDns, kStart);
  EXPECT_TRUE(pool.Remove("10.0.0.1:5", WorkerOrigin::kDns, "gone from DNS"));
  EXPECT_EQ(StateOf(pool, "10.0.0.1:5"), "dropped");
  EXPECT_TRUE(pool.TakeProbes(kStart + seconds(100)).empty()) << "a dropped worker is not probed";
  EXPECT_NE(pool.DescribeNotReady().find("dropped (gone from DNS)"), std::string::npos) << pool.DescribeNotReady();
}

TEST(WorkerPoolTest, ARefusedWorkerWaitsTheLongestBackoff) {
  PoolOptions options;
  options.max_backoff_seconds = 5;
  WorkerPool pool(options);
  pool.Add("a:1", WorkerOrigin::kStatic, kStart);
  pool.TakeProbes(kStart);
  pool.Refuse("a:1", "protocol version 2", kStart);
  EXPECT_EQ(StateOf(pool, "a:1"), "failed");
  EXPECT_EQ(*pool.NextRetry(), kStart + seconds(5));
  EXPECT_NE(pool.DescribeNotReady().find("refused: protocol version 2"), std::string::npos);
}

}  // namespace
}  // namespace neuroaction::coordinator
