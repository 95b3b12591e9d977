#include "common/problem/local/thread_pool.h"

namespace neuroaction::problem {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) threads = 1;
  workers_.reserve(static_cast<size_t>(threads));
  for (int worker = 0; worker < threads; ++worker) {
    workers_.emplace_back([this, worker] { WorkerLoop(worker); });
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::ParallelFor(int64_t count, const std::function<void(int, int64_t)>& task) {
  if (count <= 0) return;
  std::lock_guard<std::mutex> call_lock(call_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  count_ = count;
  next_index_ = 0;
  running_ = size();
  ++loop_id_;
  work_ready_.notify_all();
  work_done_.wait(lock, [this] { return running_ == 0; });
  task_ = nullptr;
}

void ThreadPool::WorkerLoop(int worker) {
  uint64_t seen_loop = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_ready_.wait(lock, [&] { return stopping_ || loop_id_ != seen_loop; });
    if (stopping_) return;
    seen_loop = loop_id_;
    // Episodes take milliseconds, so taking the lock per index costs nothing measurable.
    while (next_index_ < count_) {
      const int64_t index = next_index_++;
      const std::function<void(int, int64_t)>& task = *task_;
      lock.unlock();
      task(worker, index);
      lock.lock();
    }
    if (--running_ == 0) work_done_.notify_one();
  }
}

}  // namespace neuroaction::problem
