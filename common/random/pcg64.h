// numpy.random.PCG64: PCG XSL RR 128/64 (128-bit LCG, output from the state
// after advancing), plus numpy's 32-bit buffering. Value type: copying it
// forks the stream, and both copies continue identically.
#pragma once

#include <cstdint>

#include "common/random/pcg64_state.h"
#include "common/random/portable_random.h"
#include "common/random/seed_sequence.h"
#include "common/random/uint128.h"

namespace neuroaction::random {

class Pcg64 {
 public:
  // PCG_DEFAULT_MULTIPLIER_128 of numpy/random/src/pcg64/pcg64.h.
  static constexpr Uint128 kMultiplier = MakeUint128(2549297995355413924ULL, 4865540595714422341ULL);

  // PCG64(seed_sequence): seeds from generate_state(4, np.uint64) — words 0,1
  // are the initial state (high, low), words 2,3 the stream selector — and
  // clears the 32-bit buffer.
  explicit Pcg64(const SeedSequence& seed_sequence);

  // As after `bit_generator.state = ...`.
  explicit Pcg64(const Pcg64State& state) : state_(state) {}

  uint64_t NextUint64() {
    Step();
    return Output(state_.state);
  }

  // Low half of a fresh 64-bit output first; its high half is kept and
  // returned by the following call.
  uint32_t NextUint32() {
    if (state_.has_uint32) {
      state_.has_uint32 = false;
      return state_.uinteger;
    }
    const uint64_t next = NextUint64();
    state_.has_uint32 = true;
    state_.uinteger = static_cast<uint32_t>(next >> 32);
    return static_cast<uint32_t>(next);
  }

  // next_double: the top 53 bits of a 64-bit output, scaled to [0, 1). Does
  // not touch the 32-bit buffer.
  double NextDouble() { return UniformUnitFromBits(NextUint64()); }

  const Pcg64State& state() const { return state_; }
  void set_state(const Pcg64State& state) { state_ = state; }

  Uint128 lcg_state() const { return state_.state; }
  Uint128 increment() const { return state_.increment; }
  bool has_uint32() const { return state_.has_uint32; }
  uint32_t uinteger() const { return state_.uinteger; }

 private:
  void Step() { state_.state = state_.state * kMultiplier + state_.increment; }

  static uint64_t Output(Uint128 state) {
    const uint64_t folded = High64(state) ^ Low64(state);
    const unsigned rotation = static_cast<unsigned>(state >> 122);
    return (folded >> rotation) | (folded << ((-rotation) & 63u));
  }

  Pcg64State state_;
};

}  // namespace neuroaction::random
