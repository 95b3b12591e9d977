#include "common/problem/local/thread_pool.h"

#include <algorithm>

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
  ParallelFor(count, task, nullptr, {});
}

bool ThreadPool::ParallelFor(int64_t count, const std::function<void(int, int64_t)>& task,
                             const std::function<bool()>& abandon, std::chrono::milliseconds poll) {
  if (count <= 0) return true;
  Loop loop{.task = &task, .count = count, .next = 0, .finished = 0};
  std::unique_lock<std::mutex> lock(mutex_);
  loops_.push_back(&loop);
  work_ready_.notify_all();
  const auto finished = [&] { return loop.finished == loop.count; };
  if (!abandon) {
    loop_done_.wait(lock, finished);
    return true;
  }
  while (!loop_done_.wait_for(lock, poll, finished)) {
    lock.unlock();
    const bool give_up = abandon();
    lock.lock();
    if (!give_up || loop.next == loop.count) continue;
    // Hand out nothing more: the loop ends with the indices already taken.
    std::erase(loops_, &loop);
    loop.count = loop.next;
    loop_done_.wait(lock, finished);
    return false;
  }
  return true;
}

void ThreadPool::WorkerLoop(int worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_ready_.wait(lock, [&] { return stopping_ || !loops_.empty(); });
    if (stopping_) return;
    // Episodes take milliseconds, so taking the lock per index costs nothing measurable.
    Loop* loop = loops_.front();
    const int64_t index = loop->next++;
    if (loop->next == loop->count) loops_.pop_front();
    lock.unlock();
    (*loop->task)(worker, index);
    lock.lock();
    // The caller returns (and its Loop goes) once it sees the last one
    // finished, which it can only check under the lock held here.
    if (++loop->finished == loop->count) loop_done_.notify_all();
  }
}

}  // namespace neuroaction::problem
