// A program the test starts and owns: stdout and stderr go to files, and the
// destructor SIGKILLs and reaps it (after a SIGCONT, in case the test froze
// it), so a failing test leaves nothing running.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/binary_test.h"

namespace neuroaction::testing {

class ChildProcess {
 public:
  // Runs `argv` (argv[0] a path) with stdout to `out` and stderr to `err`.
  ChildProcess(const std::vector<std::string>& argv, const std::string& out, const std::string& err)
      : out_(out), err_(err) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out_fd < 0 || err_fd < 0) ::_exit(126);
      ::dup2(out_fd, 1);
      ::dup2(err_fd, 2);
      // Its own process group, so that a signal to the test's group (ctest's
      // timeout) does not reach it first.
      ::setpgid(0, 0);
      std::vector<char*> args;
      for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~ChildProcess() { Kill(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  std::string out() const { return ReadText(out_); }
  std::string err() const { return ReadText(err_); }

  void Signal(int signal) const {
    if (pid_ > 0 && !exit_code_) ::kill(pid_, signal);
  }

  // Kills it (if still running) and reaps it.
  void Kill() {
    if (pid_ <= 0 || reaped_) return;
    ::kill(pid_, SIGCONT);
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
  }

  // Its exit code once it has exited within `limit` (-1 when killed by a
  // signal), nullopt while it still runs.
  std::optional<int> Wait(std::chrono::milliseconds limit) {
    if (reaped_) return exit_code_;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (true) {
      int status = 0;
      const pid_t done = ::waitpid(pid_, &status, WNOHANG);
      if (done == pid_) {
        reaped_ = true;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return exit_code_;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  bool running() {
    return !Wait(std::chrono::milliseconds(0)).has_value();
  }

 private:
  pid_t pid_ = -1;
  std::string out_;
  std::string err_;
  bool reaped_ = false;
  std::optional<int> exit_code_;
};

// Polls `condition` every 10 ms for up to `limit`; whether it became true.
inline bool WaitUntil(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

}  // namespace neuroaction::testing
