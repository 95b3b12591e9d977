// The samples `neuroaction stats` compares: one number a line, blank lines
// ignored.
#pragma once

#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace neuroaction::metrics {

// Besides the file reader's 64 MiB: more numbers than this in one sample is
// not a sample of independent runs.
inline constexpr size_t kMaxSampleSize = 1'000'000;

// InvalidArgument beginning with 'source' (the file's name) for a line that
// is not a finite number (quoted by a short excerpt), more than
// kMaxSampleSize numbers, or none.
absl::StatusOr<std::vector<double>> ParseSample(absl::string_view text, absl::string_view source);

}  // namespace neuroaction::metrics
