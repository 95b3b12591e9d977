// Up-front memory checks: a run whose estimated peak exceeds what this
// process can have is refused with the figure and the limit before anything
// is allocated, instead of dying on std::bad_alloc (or the OOM killer) hours
// later.
#pragma once

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace neuroaction::io {

// The memory this process may use: the machine's physical memory, or the
// cgroup's limit (memory.max, a container's) when that is lower.
uint64_t MemoryLimitBytes();

// Decimal units with three significant digits: "812 MB", "80.0 GB", "1.20 TB".
std::string FormatBytes(double bytes);

// InvalidArgument "<what> needs an estimated <bytes> of memory (<breakdown>),
// more than the <limit> this process may use" when bytes > limit.
absl::Status CheckMemoryEstimate(absl::string_view what, double bytes, absl::string_view breakdown,
                                 uint64_t limit = MemoryLimitBytes());

}  // namespace neuroaction::io
