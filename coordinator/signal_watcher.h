// SIGTERM/SIGINT for a program with many threads: the signals are blocked in
// every thread (BlockStopSignals, before any thread starts, so that threads
// inherit the mask) and one watcher thread takes them with sigtimedwait and
// hands them to a callback, which may do anything a normal thread does
// (take locks, log), unlike a signal handler.
#pragma once

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <ctime>
#include <functional>
#include <thread>
#include <utility>

namespace neuroaction::coordinator {

// Blocks SIGTERM and SIGINT in the calling thread (and the threads it starts
// later) and returns that set.
inline sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

// Calls on_signal(signal, how many have arrived so far) for every signal of
// `signals` (blocked beforehand), on its own thread, until destroyed.
class SignalWatcher {
 public:
  SignalWatcher(const sigset_t& signals, std::function<void(int signal, int count)> on_signal)
      : signals_(signals), on_signal_(std::move(on_signal)), thread_([this] { Watch(); }) {}
  ~SignalWatcher() {
    done_ = true;
    thread_.join();
  }
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

 private:
  void Watch() {
    int count = 0;
    // Wakes up this often to see whether it should end.
    const timespec tick{0, 100'000'000};
    while (!done_) {
      siginfo_t info{};
      const int signal = sigtimedwait(&signals_, &info, &tick);
      if (signal > 0) on_signal_(signal, ++count);
    }
  }

  const sigset_t signals_;
  std::function<void(int, int)> on_signal_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace neuroaction::coordinator
