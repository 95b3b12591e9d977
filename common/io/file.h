// Whole-file reads and writes with Status errors. Files whose name ends in
// ".gz" are transparently decompressed, so golden scenarios can be stored
// compressed in the repository and read by the same code as plain ones.
//
// Reads are bounded: only regular files are read (a FIFO, a device such as
// /dev/zero or a directory is refused before it is opened, so nothing
// blocks or reads forever), a file larger than the cap is refused from its
// size, and a .gz file is inflated incrementally and abandoned as soon as
// its output passes the decompressed cap (a small gzip bomb costs at most
// the cap). Limits are refused with InvalidArgument naming the file, the
// figure and the limit.
#pragma once

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace neuroaction::io {

struct ReadLimits {
  uint64_t max_file_bytes = uint64_t{64} << 20;          // bytes on disk
  uint64_t max_decompressed_bytes = uint64_t{64} << 20;  // bytes a .gz inflates to
};

absl::StatusOr<std::string> ReadFile(absl::string_view path, const ReadLimits& limits = {});

// Inflates gzip data (one member or several concatenated, as gzip writes
// them) chunk by chunk, giving up once the output passes `limit`: what
// ReadFile does to a .gz file's bytes, for bytes that come from elsewhere.
// Errors name `source` (the file the bytes came from).
absl::StatusOr<std::string> InflateGzip(absl::string_view compressed, absl::string_view source, uint64_t limit);

// Whether `file_name` (a name, no folder) is one of WriteFile's temporaries,
// NAME.tmp-PID-TID: left behind only by a process killed in the middle of a
// write, never at a name a reader looks for.
bool IsWriteFileTemporary(absl::string_view file_name);

// Every file NeuroAction writes goes through WriteFile, but for two that
// must stay the inode they are: the run store, run.sqlite (SQLite journals
// and syncs its own writes), and run.lock (the flock'ed holder note). The
// contents go to a temporary file beside `path`, PATH.tmp-PID-TID (the same
// directory, so the rename stays on one filesystem); every write, the fsync
// and the close are checked; the temporary is then renamed over `path` and
// the directory fsync'ed, so `path` holds either its old contents or all of
// the new ones, never a part. On any error the temporary is removed and the
// Status names `path` and the system's reason, e.g. "cannot write
// 'run/front.csv': No space left on device" (ResourceExhausted for a full
// disk or quota, PermissionDenied when the file cannot be created or
// renamed, DataLoss for other write and sync errors).
absl::Status WriteFile(absl::string_view path, absl::string_view contents);

}  // namespace neuroaction::io
