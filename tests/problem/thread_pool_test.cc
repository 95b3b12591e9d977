#include "common/problem/local/thread_pool.h"

#include <atomic>
#include <cstdint>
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

}  // namespace
}  // namespace neuroaction::problem
