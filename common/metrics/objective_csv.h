// The objective table `neuroaction hv` reads: a CSV file whose header names
// the objective columns f1..fM (any order; other columns such as x1.. are
// ignored), one point a row. A UTF-8 byte order mark and blank lines are
// skipped; header cells may be quoted.
#pragma once

#include <cstddef>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/metrics/pareto.h"

namespace neuroaction::metrics {

// Bounds on the table (besides the file reader's 64 MiB): exact hypervolume
// in more dimensions, or of more points, is not a computation that ends.
inline constexpr size_t kMaxObjectiveRows = 1'000'000;
inline constexpr size_t kMaxObjectiveCsvColumns = 1'000'000;
inline constexpr int kMaxObjectiveColumns = 32;

// The rows' f1..fM values. InvalidArgument beginning with 'source' (the
// file's name) for an empty text, a header without f columns or with a gap
// (f3 but no f2) or a repeated one, a row with another cell count than the
// header, a cell that is not a finite number (quoted by a short excerpt), no
// data rows, and each bound above.
absl::StatusOr<PointSet> ParseObjectiveCsv(absl::string_view text, absl::string_view source);

}  // namespace neuroaction::metrics
