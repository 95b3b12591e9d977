#include "common/problem/local/thread_pool.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::problem {
namespace {

TEST(ThreadPoolTest, RunsEveryIndexOnceOnEveryLoop) {
  ThreadPool pool(3);
  EXPECT_EQ(pool.size(), 3);
  for (int loop = 0; loop < 20; ++loop) {
    const int64_t count = 1 + loop * 7;
    std::vector<std::atomic<int>> calls(static_cast<size_t>(count));
    std::atomic<bool> bad_worker = false;
    pool.ParallelFor(count, [&](int worker, int64_t index) {
      if (worker < 0 || worker >= 3) bad_worker = true;
      calls[static_cast<size_t>(index)]++;
    });
    for (int64_t i = 0; i < count; ++i) EXPECT_EQ(calls[static_cast<size_t>(i)].load(), 1) << "loop " << loop;
    EXPECT_FALSE(bad_worker);
  }
  pool.ParallelFor(0, [](int, int64_t) { FAIL() << "no index to run"; });
}

// A worker process runs one batch while the next is queued: the second
// call's indices must start on the thread the first call no longer needs,
// not wait for the first call's last index. Here that last index waits for
// the second call to run; run one after the other, they would wait out the
// 10 s limit instead.
TEST(ThreadPoolTest, AFreeThreadStartsOnTheNextCallWhileTheLastIndexOfTheFirstRuns) {
  ThreadPool pool(2);
  std::mutex mutex;
  std::condition_variable changed;
  bool second_started = false;
  bool first_waited_out = false;
  std::atomic<int> first_running = 0;
  std::thread first([&] {
    pool.ParallelFor(2, [&](int, int64_t index) {
      if (index != 0) return;
      ++first_running;
      std::unique_lock lock(mutex);
      first_waited_out = !changed.wait_for(lock, std::chrono::seconds(10), [&] { return second_started; });
    });
  });
  // The second call comes once the first one's slow index runs.
  while (first_running.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::vector<int> calls(5, 0);
  pool.ParallelFor(5, [&](int, int64_t index) {
    std::lock_guard lock(mutex);
    ++calls[static_cast<size_t>(index)];
    second_started = true;
    changed.notify_all();
  });
  first.join();
  EXPECT_FALSE(first_waited_out) << "the second call waited for the first call's last index";
  EXPECT_EQ(calls, std::vector<int>(5, 1));
}

// Many callers at once: every index of every call runs exactly once, and
// each call returns only after its own indices are done.
TEST(ThreadPoolTest, ConcurrentCallsEachRunEveryIndexOnce) {
  ThreadPool pool(3);
  constexpr int kCallers = 6;
  std::vector<std::thread> callers;
  std::vector<std::vector<std::atomic<int>>> calls(kCallers);
  std::atomic<int> unfinished_at_return = 0;
  for (int c = 0; c < kCallers; ++c) {
    calls[static_cast<size_t>(c)] = std::vector<std::atomic<int>>(static_cast<size_t>(50 + c * 13));
    callers.emplace_back([&, c] {
      std::vector<std::atomic<int>>& mine = calls[static_cast<size_t>(c)];
      for (int repeat = 0; repeat < 20; ++repeat) {
        std::vector<std::atomic<int>> done(mine.size());
        pool.ParallelFor(static_cast<int64_t>(mine.size()), [&](int, int64_t index) {
          ++mine[static_cast<size_t>(index)];
          ++done[static_cast<size_t>(index)];
        });
        for (const std::atomic<int>& d : done) {
          if (d.load() != 1) ++unfinished_at_return;
        }
      }
    });
  }
  for (std::thread& caller : callers) caller.join();
  EXPECT_EQ(unfinished_at_return.load(), 0);
  for (int c = 0; c < kCallers; ++c) {
    for (const std::atomic<int>& count : calls[static_cast<size_t>(c)]) EXPECT_EQ(count.load(), 20) << "caller " << c;
  }
}

// A worker whose caller gave up on a batch (another worker's copy answered)
// must stop starting its episodes: the indices running finish, no new one
// starts, the call says it did not run them all, and the pool stays usable.
TEST(ThreadPoolTest, AnAbandonedCallStartsNoFurtherIndexAndReturnsOnceTheRunningOnesEnd) {
  ThreadPool pool(2);
  std::atomic<int> started = 0;
  std::atomic<bool> give_up = false;
  std::atomic<int> asked = 0;
  const bool all_ran = pool.ParallelFor(
      1000,
      [&](int, int64_t) {
        if (++started == 4) give_up = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      },
      [&] {
        ++asked;
        return give_up.load();
      },
      std::chrono::milliseconds(1));
  EXPECT_FALSE(all_ran);
  EXPECT_GT(asked.load(), 0);
  const int after_return = started.load();
  EXPECT_GE(after_return, 4);
  EXPECT_LT(after_return, 20) << "indices kept starting after the caller gave up";
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(started.load(), after_return) << "an index started after the call returned";

  std::atomic<int> second = 0;
  EXPECT_TRUE(pool.ParallelFor(10, [&](int, int64_t) { ++second; }, [] { return false; },
                               std::chrono::milliseconds(1)));
  EXPECT_EQ(second.load(), 10) << "a call never abandoned runs every index";
}

}  // namespace
}  // namespace neuroaction::problem
