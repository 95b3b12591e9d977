// The random source of every MOEA in this folder. Wraps std::mt19937_64
// (whose sequence is fixed by the C++ standard) and derives doubles
// (common/random/portable_random.h), integers and permutations with our own
// arithmetic instead of <random> distributions, whose algorithms differ
// between standard libraries: a run is then reproducible bit for bit on any
// platform, and the whole state is one string that SaveState/RestoreState
// can carry.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "common/random/portable_random.h"

namespace neuroaction::moea {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double Uniform01() { return random::UniformUnit(engine_); }

  // Uniform in [lower, upper).
  double Uniform(double lower, double upper) { return lower + (upper - lower) * Uniform01(); }

  // Advances the state as `count` Uniform01 calls would.
  void Discard(unsigned long long count) { engine_.discard(count); }

  // Uniform integer in [0, n); n must be positive. Rejection sampling keeps it unbiased.
  int UniformInt(int n);

  // A uniformly random permutation of 0..n-1 (Fisher-Yates).
  std::vector<int> Permutation(int n);

  // Shuffles `values` in place (Fisher-Yates).
  template <typename T>
  void Shuffle(std::vector<T>& values) {
    for (int i = static_cast<int>(values.size()) - 1; i > 0; --i) {
      const int j = UniformInt(i + 1);
      std::swap(values[i], values[j]);
    }
  }

  // Exact engine state as text (the standard's operator<< format).
  std::string SerializeState() const;
  absl::Status RestoreState(absl::string_view state);

  bool operator==(const Rng& other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace neuroaction::moea
