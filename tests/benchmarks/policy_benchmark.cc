// Cost of the policy operations on the evaluation hot path: one forward pass
// per policy step, one decode per candidate, one initial draw per individual.
#include <random>
#include <vector>

#include "benchmark/benchmark.h"
#include "common/policy/architecture.h"
#include "common/policy/bounds.h"
#include "common/policy/encoding.h"
#include "common/policy/initialization.h"
#include "common/policy/mlp_policy.h"

namespace {

using neuroaction::policy::PolicyArchitecture;

std::vector<float> ObservationFor(int size) {
  std::vector<float> observation(size);
  for (int i = 0; i < size; ++i) observation[i] = 0.05f * static_cast<float>(i % 7) - 0.1f;
  return observation;
}

void BM_Act(benchmark::State& state) {
  const PolicyArchitecture architecture;
  const auto policy = *neuroaction::policy::InitialPolicy(architecture, uint64_t{1});
  const std::vector<float> observation = ObservationFor(architecture.observation_size);
  for (auto _ : state) benchmark::DoNotOptimize(*policy.Act(observation));
}
BENCHMARK(BM_Act);

void BM_Decode(benchmark::State& state) {
  const PolicyArchitecture architecture;
  const Eigen::VectorXd x = neuroaction::policy::EncodePolicy(
      *neuroaction::policy::InitialPolicy(architecture, uint64_t{2}));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        neuroaction::policy::DecodePolicy(architecture, std::span<const double>(x.data(), x.size())));
  }
}
BENCHMARK(BM_Decode);

void BM_InitialDecisionVector(benchmark::State& state) {
  const PolicyArchitecture architecture;
  const auto bounds = *neuroaction::policy::UniformBounds(architecture);
  std::mt19937_64 rng(3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(neuroaction::policy::InitialDecisionVector(architecture, bounds, rng));
  }
}
BENCHMARK(BM_InitialDecisionVector);

}  // namespace

BENCHMARK_MAIN();
