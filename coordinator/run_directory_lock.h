// One coordinator per run directory: DIR/run.lock, held with flock(2) for as
// long as the coordinator runs and naming its holder (PID and host), so that
// a second coordinator on the same directory is refused with a message that
// says who has it. The kernel drops the lock when its holder dies, so a
// coordinator killed with SIGKILL leaves a file that no longer locks anything
// and the next coordinator takes it over. Released (and the file removed) on
// destruction.
#pragma once

#include <string>
#include <utility>

#include "absl/status/statusor.h"

namespace neuroaction::coordinator {

inline constexpr char kRunLockFileName[] = "run.lock";

class RunDirectoryLock {
 public:
  // Locks `directory` (which must exist). FailedPrecondition naming the
  // holder's PID and host when another process holds it; PermissionDenied
  // when the lock file cannot be created or written (the directory is not
  // writable).
  static absl::StatusOr<RunDirectoryLock> Acquire(const std::string& directory);

  RunDirectoryLock(RunDirectoryLock&& other) noexcept;
  RunDirectoryLock& operator=(RunDirectoryLock&& other) noexcept;
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;
  ~RunDirectoryLock();

  const std::string& path() const { return path_; }

 private:
  RunDirectoryLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  void Release();

  int fd_ = -1;
  std::string path_;
};

}  // namespace neuroaction::coordinator
