// The peak memory of a population run, estimated from its sizes before
// anything is allocated (io::CheckMemoryEstimate refuses what does not fit).
#pragma once

#include <cstdint>
#include <string>

namespace neuroaction::moea {

struct MemoryEstimate {
  double bytes = 0;
  std::string breakdown;  // the terms and their sizes, for the refusal message
};

// Every algorithm here holds, at its peak in a generation, the parents, the
// offspring and their merged selection pool (4 N rows of float64 decisions
// and objectives), and sorts the 2 N-point pool into non-dominated fronts,
// keeping up to (2 N)^2 / 2 domination indices (int32); the sort's term
// dominates for large populations, the rows' for long vectors.
MemoryEstimate PopulationRunMemory(int64_t population, int64_t variables, int64_t objectives);

}  // namespace neuroaction::moea
