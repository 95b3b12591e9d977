#include "common/io/file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace neuroaction::io {
namespace {

constexpr size_t kChunk = size_t{1} << 16;

// What a non-regular file is, for the refusal message.
const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

absl::Status NotRegular(const std::string& path, mode_t mode) {
  return absl::InvalidArgumentError(
      absl::StrCat("'", path, "' is ", KindOf(mode), ": expected a regular file"));
}

absl::Status TooLarge(const std::string& path, uint64_t size, uint64_t limit) {
  return absl::InvalidArgumentError(
      absl::StrCat("'", path, "' is ", size, " bytes: at most ", limit, " are read"));
}

// Closes the descriptor on every path out of ReadRegularFile.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// The bytes of a regular file of at most `limit` bytes. The type and size
// are checked on the path before opening (opening a FIFO would block) and
// again on the open descriptor (the path may have been replaced meanwhile);
// reading stops one byte past the limit, so a file that grows is refused too.
absl::StatusOr<std::string> ReadRegularFile(const std::string& path, uint64_t limit) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return absl::NotFoundError(absl::StrCat("cannot open '", path, "': ", std::strerror(errno)));
  }
  if (!S_ISREG(info.st_mode)) return NotRegular(path, info.st_mode);
  if (static_cast<uint64_t>(info.st_size) > limit) return TooLarge(path, static_cast<uint64_t>(info.st_size), limit);
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) return absl::NotFoundError(absl::StrCat("cannot open '", path, "': ", std::strerror(errno)));
  if (::fstat(file.fd, &info) != 0 || !S_ISREG(info.st_mode)) return NotRegular(path, info.st_mode);
  std::string contents;
  contents.reserve(static_cast<size_t>(info.st_size));
  char buffer[kChunk];
  while (true) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return absl::DataLossError(absl::StrCat("error reading '", path, "': ", std::strerror(errno)));
    if (n == 0) break;
    contents.append(buffer, static_cast<size_t>(n));
    if (contents.size() > limit) return TooLarge(path, contents.size(), limit);
  }
  return contents;
}

// A full disk, a quota or a file size limit, whatever the step.
absl::StatusCode CodeOf(int error, absl::StatusCode otherwise) {
  return error == ENOSPC || error == EDQUOT || error == EFBIG ? absl::StatusCode::kResourceExhausted : otherwise;
}

absl::Status WriteError(const std::string& path, int error, absl::StatusCode otherwise) {
  return absl::Status(CodeOf(error, otherwise), absl::StrCat("cannot write '", path, "': ", std::strerror(error)));
}

// Makes a rename into the directory of `path` durable. Filesystems that
// cannot sync a directory (EINVAL) are left as they are.
absl::Status SyncDirectoryOf(const std::string& path) {
  const std::string directory = std::filesystem::path(path).parent_path().string();
  const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return absl::OkStatus();  // a directory one may write but not read
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0 && error != EINVAL) {
    return absl::Status(CodeOf(error, absl::StatusCode::kDataLoss),
                        absl::StrCat("cannot sync the directory of '", path, "': ", std::strerror(error)));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::string> InflateGzip(absl::string_view compressed, absl::string_view source, uint64_t limit) {
  const std::string path(source);
  if (compressed.size() < 2 || static_cast<unsigned char>(compressed[0]) != 0x1f ||
      static_cast<unsigned char>(compressed[1]) != 0x8b) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' is not a gzip file (its name ends in .gz)"));
  }
  z_stream stream{};
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) {
    return absl::InternalError(absl::StrCat("cannot inflate '", path, "': zlib initialisation failed"));
  }
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  stream.avail_in = static_cast<uInt>(compressed.size());
  std::string contents;
  char buffer[kChunk];
  absl::Status status = absl::OkStatus();
  while (true) {
    stream.next_out = reinterpret_cast<Bytef*>(buffer);
    stream.avail_out = sizeof buffer;
    const int code = inflate(&stream, Z_NO_FLUSH);
    if (code != Z_OK && code != Z_STREAM_END && code != Z_BUF_ERROR) {
      status = absl::InvalidArgumentError(absl::StrCat("corrupt gzip file '", path, "': ",
                                                stream.msg != nullptr ? stream.msg : "invalid data"));
      break;
    }
    contents.append(buffer, sizeof buffer - stream.avail_out);
    if (contents.size() > limit) {
      status = absl::InvalidArgumentError(absl::StrCat("'", path, "' inflates to more than ", limit,
                                                       " bytes: at most ", limit, " are read"));
      break;
    }
    if (code == Z_STREAM_END) {
      if (stream.avail_in == 0) break;
      inflateReset(&stream);  // the next member of a multi-member file
      continue;
    }
    if (code == Z_BUF_ERROR || (stream.avail_in == 0 && stream.avail_out != 0)) {
      status = absl::InvalidArgumentError(absl::StrCat("truncated gzip file '", path, "'"));
      break;
    }
  }
  inflateEnd(&stream);
  if (!status.ok()) return status;
  return contents;
}

absl::StatusOr<std::string> ReadFile(absl::string_view path_view, const ReadLimits& limits) {
  const std::string path(path_view);
  absl::StatusOr<std::string> contents = ReadRegularFile(path, limits.max_file_bytes);
  if (!contents.ok() || !absl::EndsWith(path, ".gz")) return contents;
  return InflateGzip(*contents, path, limits.max_decompressed_bytes);
}

// WriteFile's temporaries are PATH + this + "PID-TID".
constexpr absl::string_view kTemporaryInfix = ".tmp-";

bool IsWriteFileTemporary(absl::string_view file_name) {
  const size_t mark = file_name.rfind(kTemporaryInfix);
  if (mark == absl::string_view::npos || mark == 0) return false;
  const absl::string_view ids = file_name.substr(mark + kTemporaryInfix.size());  // PID-TID
  const size_t dash = ids.find('-');
  if (dash == absl::string_view::npos || dash == 0 || dash + 1 == ids.size()) return false;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i != dash && !absl::ascii_isdigit(static_cast<unsigned char>(ids[i]))) return false;
  }
  return true;
}

absl::Status WriteFile(absl::string_view path_view, absl::string_view contents) {
  const std::string path(path_view);
  // Unique to this thread of this process, so concurrent writers of one
  // path never share a temporary; a crashed writer's leftover is reused.
  const std::string temporary = absl::StrCat(path, kTemporaryInfix, ::getpid(), "-", ::gettid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return WriteError(path, errno, absl::StatusCode::kPermissionDenied);
  const auto abandon = [&](int error, absl::StatusCode code) {
    ::close(fd);
    ::unlink(temporary.c_str());
    return WriteError(path, error, code);
  };
  for (size_t written = 0; written < contents.size();) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return abandon(errno, absl::StatusCode::kDataLoss);
    written += static_cast<size_t>(n);
  }
  // Delayed allocation and network filesystems report a full disk only here.
  if (::fsync(fd) != 0) return abandon(errno, absl::StatusCode::kDataLoss);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    return WriteError(path, error, absl::StatusCode::kDataLoss);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    return absl::Status(CodeOf(error, absl::StatusCode::kPermissionDenied),
                        absl::StrCat("cannot rename '", temporary, "' to '", path, "': ", std::strerror(error)));
  }
  return SyncDirectoryOf(path);
}

}  // namespace neuroaction::io
