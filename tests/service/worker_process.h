// A real neuroaction-worker process for tests: started with posix_spawn,
// its stderr captured to a file, its address read from the "listening on
// HOST:PORT" line (with a bounded wait), and killed in the destructor if the
// test has not stopped it.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/binary_test.h"

extern char** environ;

namespace neuroaction::testing {

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  // Starts `program` with `arguments`, stderr to `stderr_path`; false if it
  // cannot be started.
  bool Start(const std::string& program, const std::vector<std::string>& arguments, const std::string& stderr_path) {
    stderr_path_ = stderr_path;
    std::vector<std::string> words = {program};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    const int error = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) pid_ = -1;
    return error == 0;
  }

  // What the process wrote to stderr so far.
  std::string Stderr() const { return ReadText(stderr_path_); }

  // Polls stderr until it contains `text` (true) or `limit` passes or the
  // process exits (false).
  bool WaitForStderr(const std::string& text, std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (Stderr().find(text) != std::string::npos) return true;
      if (Exited()) return Stderr().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  void Signal(int signal) const {
    if (pid_ > 0) ::kill(pid_, signal);
  }

  // The exit code once the process has exited within `limit` (-1 for a
  // death by signal); nullopt if it is still running.
  std::optional<int> WaitForExit(std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (!Exited()) {
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return exit_code_;
  }

 private:
  bool Exited() {
    if (pid_ <= 0) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    pid_ = -1;
    return true;
  }

  pid_t pid_ = -1;
  int exit_code_ = -1;
  std::string stderr_path_;
};

// neuroaction-worker on 127.0.0.1, any free port.
class WorkerProcess : public ChildProcess {
 public:
  // Starts the worker with `extra` flags and waits (up to 20 s) for its
  // "listening on" line; the address it logged, or "" on failure.
  std::string Start(const std::string& stderr_path, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> arguments = {"--listen", "127.0.0.1:0"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    if (!ChildProcess::Start(std::string(NEUROACTION_BIN_DIR) + "/neuroaction-worker", arguments, stderr_path)) {
      return "";
    }
    const std::string marker = "listening on ";
    if (!WaitForStderr(marker, std::chrono::seconds(20))) return "";
    for (int attempt = 0; attempt < 100; ++attempt) {  // the line's end may lag a moment
      const std::string text = Stderr();
      const size_t begin = text.find(marker) + marker.size();
      const size_t end = text.find('\n', begin);
      if (end != std::string::npos) return text.substr(begin, end - begin);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
  }
};

}  // namespace neuroaction::testing
