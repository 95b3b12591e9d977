// A tmpfs of a few kilobytes mounted for one test, to see what the code and
// the binaries do on a full disk. It is mounted in a mount namespace of the
// test process's own (unshare(CLONE_NEWNS), "/" made private), so the
// binaries the test starts see it and nobody else does, and it vanishes with
// the process even when the test crashes; the destructor unmounts it too.
// Mounting needs root with CAP_SYS_ADMIN: where it is not permitted,
// mounted() is false and reason() says why, for GTEST_SKIP.
#pragma once

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace neuroaction::testing {

class TinyTmpfs {
 public:
  // Mounts a tmpfs of `size` bytes (a multiple of the page size) at
  // `directory`, which is created.
  TinyTmpfs(const std::filesystem::path& directory, size_t size) : directory_(directory) {
    std::filesystem::create_directories(directory_);
    if (::unshare(CLONE_NEWNS) != 0) {
      reason_ = std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
      return;
    }
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
      reason_ = std::string("making / private: ") + std::strerror(errno);
      return;
    }
    const std::string options = "size=" + std::to_string(size);
    if (::mount("tmpfs", directory_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      reason_ = "mount -t tmpfs -o " + options + " tmpfs " + directory_.string() + ": " + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~TinyTmpfs() {
    if (mounted_) ::umount2(directory_.c_str(), MNT_DETACH);
  }
  TinyTmpfs(const TinyTmpfs&) = delete;
  TinyTmpfs& operator=(const TinyTmpfs&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& reason() const { return reason_; }
  const std::filesystem::path& directory() const { return directory_; }

  // Takes every free byte with a file `name`, so that the next write of
  // any data fails with ENOSPC; whether the disk ended up full.
  bool Fill(const std::string& name = "filler") const {
    const int fd = ::open((directory_ / name).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const std::string chunk(4096, 'f');
    while (::write(fd, chunk.data(), chunk.size()) > 0) {
    }
    const bool full = errno == ENOSPC;
    ::close(fd);
    return full;
  }

 private:
  std::filesystem::path directory_;
  bool mounted_ = false;
  std::string reason_;
};

}  // namespace neuroaction::testing
