#include "coordinator/run_directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

// How the lock file names its holder, e.g. "PID 4242 on host node7".
std::string ThisProcess() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "(unknown)");
  return absl::StrCat("PID ", ::getpid(), " on host ", host);
}

// What the holder wrote into the lock file (it may not have written yet).
std::string Holder(int fd) {
  char buffer[512];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  const std::string text(absl::StripAsciiWhitespace(absl::string_view(buffer, n > 0 ? static_cast<size_t>(n) : 0)));
  return text.empty() ? "a process that has not written its PID and host yet" : text;
}

bool SameFile(int fd, const std::string& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

absl::Status WriteHolder(int fd, const std::string& path) {
  const std::string text = ThisProcess() + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()) ||
      ::fsync(fd) != 0) {
    // A full disk is a failure of the machine (exit 1), not of --out.
    const int error = errno;
    return absl::Status(error == ENOSPC || error == EDQUOT ? absl::StatusCode::kResourceExhausted
                                                          : absl::StatusCode::kPermissionDenied,
                        absl::StrCat("cannot write the lock file ", path, ": ", std::strerror(error)));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<RunDirectoryLock> RunDirectoryLock::Acquire(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / kRunLockFileName).string();
  // A holder that ends removes the file; if that happens between our open
  // and our flock, we locked a file nobody else will open: try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      return absl::PermissionDeniedError(
          absl::StrCat("cannot create the lock file ", path, ": ", std::strerror(errno), " (is ", directory,
                       " writable?)"));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = Holder(fd);
      ::close(fd);
      if (error == EWOULDBLOCK) {
        return absl::FailedPreconditionError(absl::StrCat(directory, " is in use by another coordinator: ", holder,
                                                          " holds ", path, "; wait for it to end or stop it"));
      }
      return absl::InternalError(absl::StrCat("cannot lock ", path, ": ", std::strerror(error)));
    }
    if (!SameFile(fd, path)) {
      ::close(fd);
      continue;
    }
    if (absl::Status s = WriteHolder(fd, path); !s.ok()) {
      ::unlink(path.c_str());
      ::close(fd);
      return s;
    }
    return RunDirectoryLock(fd, path);
  }
  return absl::InternalError(absl::StrCat("cannot lock ", path, ": it was replaced 100 times in a row"));
}

RunDirectoryLock::RunDirectoryLock(RunDirectoryLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)) {}

RunDirectoryLock& RunDirectoryLock::operator=(RunDirectoryLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
  }
  return *this;
}

RunDirectoryLock::~RunDirectoryLock() { Release(); }

void RunDirectoryLock::Release() {
  if (fd_ < 0) return;
  // Removed while still locked, so that no one takes over a file that is
  // about to disappear (Acquire checks that what it locked is still there).
  if (::unlink(path_.c_str()) != 0) spdlog::warn("cannot remove the lock file {}: {}", path_, std::strerror(errno));
  ::close(fd_);
  fd_ = -1;
}

}  // namespace neuroaction::coordinator
