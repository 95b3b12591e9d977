// Every random seed of an experiment is a pure function of the run seed, so
// the same run seed reproduces a run bit for bit on any number of threads or
// machines. Seeds are derived by chaining the SplitMix64 output function
// (Steele, Lea, Flood 2014; Vigna's splitmix64.c):
//
//   Mix64(x)  = splitmix64's first output from state x:
//               z = x + 0x9E3779B97F4A7C15
//               z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9
//               z = (z ^ (z >> 27)) * 0x94D049BB133111EB
//               return z ^ (z >> 31)
//   DeriveSeed(run, stream, a, b) =
//               Mix64(Mix64(Mix64(Mix64(run) ^ stream) ^ a) ^ b)
//
// Episode seeds (the argument of highway-env's reset(seed=...)) are 32-bit,
// so they can be replayed in Python as they are:
//   training seeds lie in [0, 2^31):   DeriveSeed(run, kTrainingEpisodes, g, j) >> 33
//   test seeds lie in [2^31, 2^32):    2^31 | DeriveSeed(run, kTestEpisodes, 0, j) >> 33
// which makes the two sets disjoint by construction. A set of `count` seeds is
// the first `count` distinct values of the sequence j = 0, 1, 2, ...
#pragma once

#include <cstdint>
#include <vector>

namespace neuroaction::problem {

// Independent purposes drawing from one run seed.
enum class SeedStream : uint64_t {
  kTrainingEpisodes = 1,
  kTestEpisodes = 2,
  kInitialPopulation = 3,
  kAlgorithm = 4,
  // Stochastic action selection inside one episode, keyed by the episode seed.
  kActionSampling = 5,
  // The MORL-PG baseline's draws (common/baseline/morl_pg.h): a = the weight
  // vector's index, b = 0 for its initial policy, 1 for its action sampling.
  kPolicyGradient = 6,
};

inline constexpr uint64_t kTestSeedBit = uint64_t{1} << 31;

uint64_t Mix64(uint64_t x);

uint64_t DeriveSeed(uint64_t run_seed, SeedStream stream, uint64_t a, uint64_t b);

// The common random numbers of one generation: the `count` episode seeds on
// which every candidate of generation `generation` (1 = the initial
// population) is evaluated.
std::vector<uint64_t> TrainingSeeds(uint64_t run_seed, int64_t generation, int count);

// The held-out seeds on which the final front is re-evaluated.
std::vector<uint64_t> TestSeeds(uint64_t run_seed, int count);

inline bool IsTestSeed(uint64_t seed) { return seed >= kTestSeedBit && seed < (kTestSeedBit << 1); }

}  // namespace neuroaction::problem
