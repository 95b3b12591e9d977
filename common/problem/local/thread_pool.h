// A fixed set of worker threads that runs parallel loops, so the threads (and
// whatever per-thread state a caller keys by worker index, such as one
// simulator per thread) are created once and reused across batches.
#pragma once

#include <condition_variable>
#include <cstdint>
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
  // the threads (worker in [0, size()) identifies the calling thread), and
  // returns when every call has returned. Indices are handed out in
  // increasing order as threads become free, so which worker runs which index
  // varies; callers that need reproducible results must make each call's
  // result depend on the index only. Concurrent ParallelFor calls run one
  // after the other. `task` must not throw.
  void ParallelFor(int64_t count, const std::function<void(int worker, int64_t index)>& task);

 private:
  void WorkerLoop(int worker);

  std::mutex call_mutex_;  // serialises ParallelFor calls
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  const std::function<void(int, int64_t)>* task_ = nullptr;
  int64_t count_ = 0;
  int64_t next_index_ = 0;
  int running_ = 0;         // workers still busy with the current loop
  uint64_t loop_id_ = 0;    // incremented per ParallelFor, wakes the workers
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace neuroaction::problem
