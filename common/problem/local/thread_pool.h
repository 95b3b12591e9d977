// A fixed set of worker threads that runs parallel loops, so the threads (and
// whatever per-thread state a caller keys by worker index, such as one
// simulator per thread) are created once and reused across batches.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace neuroaction::problem {

class ThreadPool {
 public:
  // threads >= 1.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }

  // Calls task(worker, index) once for every index in [0, count), spread over
  // the threads (worker in [0, size()) identifies the calling thread, which
  // runs one task at a time), and returns when every call has returned.
  // Indices are handed out in increasing order as threads become free, so
  // which worker runs which index varies; callers that need reproducible
  // results must make each call's result depend on the index only.
  //
  // Concurrent calls share the threads: their indices are handed out call by
  // call, in the order the calls came, and a thread that finds every index of
  // the oldest call taken starts on the next call's instead of idling until
  // the oldest call's last index is done. (A worker process evaluating one
  // batch while the next is queued keeps all its threads busy that way.)
  // `task` must not throw.
  void ParallelFor(int64_t count, const std::function<void(int worker, int64_t index)>& task);

  // The same, for a caller that may give up: while it waits it asks
  // `abandon` (if given) every `poll` (on its own thread, so `abandon` may
  // use what is only safe there); once that says true, indices not yet
  // handed out are never run, and it returns, false, when the ones already
  // running have returned. True when every index ran.
  bool ParallelFor(int64_t count, const std::function<void(int worker, int64_t index)>& task,
                   const std::function<bool()>& abandon, std::chrono::milliseconds poll);

 private:
  // One ParallelFor call; lives on its caller's stack until finished == count.
  struct Loop {
    const std::function<void(int, int64_t)>* task = nullptr;
    int64_t count = 0;
    int64_t next = 0;      // next index to hand out
    int64_t finished = 0;  // indices whose task returned
  };

  void WorkerLoop(int worker);

  std::mutex mutex_;
  std::condition_variable work_ready_;  // a loop was queued, or stopping_
  std::condition_variable loop_done_;   // some loop finished its last index
  std::deque<Loop*> loops_;             // loops with indices left to hand out, oldest first
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace neuroaction::problem
