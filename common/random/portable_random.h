// The one conversion of random 64-bit words into uniform doubles, and the
// Gaussian draws built on it. Everything here is plain arithmetic on the raw
// outputs of a 64-bit engine (std::mt19937_64, whose sequence the C++
// standard fixes, or Pcg64): the standard distributions
// (std::uniform_real_distribution, std::normal_distribution) are
// implementation-defined, so using them would make initial populations,
// variation and sampled actions differ between libstdc++ and libc++ builds.
// Header only, standard library only (the simulator may use it).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace neuroaction::random {

// Uniform on [0, 1): the top 53 bits of `bits` times 2^-53 (numpy's
// random_standard_uniform, and our MOEAs' and policies' draw).
inline double UniformUnitFromBits(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

inline double UniformUnit(std::mt19937_64& rng) { return UniformUnitFromBits(rng()); }

// Standard normal pairs by the Box-Muller transform; each call consumes two
// generator outputs and yields two independent N(0, 1) values.
struct NormalPair {
  double first;
  double second;
};

inline NormalPair StandardNormalPair(std::mt19937_64& rng) {
  // (0, 1], which keeps log() finite: one step of 2^-53 up from [0, 1)
  // (exact, as both terms and the sum are multiples of 2^-53 not above 1).
  const double u1 = UniformUnitFromBits(rng()) + 0x1.0p-53;
  const double u2 = UniformUnit(rng);
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

}  // namespace neuroaction::random
