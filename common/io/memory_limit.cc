#include "common/io/memory_limit.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/strip.h"

namespace neuroaction::io {

uint64_t MemoryLimitBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGESIZE);
  uint64_t limit = pages > 0 && page_size > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(page_size)
                                              : UINT64_MAX;
  // cgroup v2; "max" (no limit) does not parse and changes nothing.
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string text;
  uint64_t cgroup_limit = 0;
  if (cgroup >> text && absl::SimpleAtoi(text, &cgroup_limit) && cgroup_limit > 0) {
    limit = std::min(limit, cgroup_limit);
  }
  return limit;
}

std::string FormatBytes(double bytes) {
  constexpr const char* kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  size_t unit = 0;
  while (bytes >= 1000 && unit + 1 < std::size(kUnits)) {
    bytes /= 1000;
    ++unit;
  }
  if (unit == 0) return absl::StrCat(static_cast<uint64_t>(bytes), " bytes");
  const int decimals = bytes >= 100 ? 0 : bytes >= 10 ? 1 : 2;
  return absl::StrFormat("%.*f %s", decimals, bytes, kUnits[unit]);
}

absl::Status CheckMemoryEstimate(absl::string_view what, double bytes, absl::string_view breakdown, uint64_t limit) {
  if (bytes <= static_cast<double>(limit)) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(what, " needs an estimated ", FormatBytes(bytes), " of memory (",
                                                 breakdown, "), more than the ",
                                                 FormatBytes(static_cast<double>(limit)),
                                                 " this process may use"));
}

}  // namespace neuroaction::io
