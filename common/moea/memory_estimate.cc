#include "common/moea/memory_estimate.h"

#include "absl/strings/str_cat.h"
#include "common/io/memory_limit.h"

namespace neuroaction::moea {

MemoryEstimate PopulationRunMemory(int64_t population, int64_t variables, int64_t objectives) {
  const double n = static_cast<double>(population);
  const double rows = 4 * n * static_cast<double>(variables + objectives) * 8;
  const double sort = (2 * n) * (2 * n) / 2 * 4;
  MemoryEstimate estimate;
  estimate.bytes = rows + sort;
  estimate.breakdown =
      absl::StrCat("parents, offspring and their merged pool: 4 x ", population, " x ", variables + objectives,
                   " values x 8 bytes = ", io::FormatBytes(rows), "; their non-dominated sort: (2 x ", population,
                   ")^2 / 2 x 4 bytes = ", io::FormatBytes(sort));
  return estimate;
}

}  // namespace neuroaction::moea
