// The paper's one-machine experiment (NSGA-II, population 50, 1000
// evaluations, 2 episodes each, 100 test seeds, highway-v0 defaults) run
// in-process on 1 and 2 evaluation threads, as neuroaction-coordinator runs
// it. Prints wall-clock seconds of the generation loop and of the test
// re-evaluation, and checks that both thread counts give the same front.
//
//   bench_experiment [repetitions=1] [seed=0]
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/problem/local/local_evaluator.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "spdlog/spdlog.h"

namespace {

namespace coordinator = neuroaction::coordinator;

// CPU seconds of all threads of this process: on a shared machine the
// wall-clock figures depend on the load, this one much less.
double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

bool SameFront(const coordinator::ExperimentResult& a, const coordinator::ExperimentResult& b) {
  if (a.front.size() != b.front.size()) return false;
  for (size_t i = 0; i < a.front.size(); ++i) {
    if (a.front[i].decision != b.front[i].decision || a.front[i].train_objectives != b.front[i].train_objectives ||
        a.front[i].test_objectives != b.front[i].test_objectives) {
      return false;
    }
  }
  return a.hv_train == b.hv_train && a.hv_test == b.hv_test;
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 1;
  const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  spdlog::set_level(spdlog::level::warn);

  neuroaction::proto::ExperimentConfig config;  // every field at the paper's default
  config.set_seed(seed);
  absl::StatusOr<coordinator::ExperimentSettings> settings = coordinator::ResolveExperimentConfig(config);
  if (!settings.ok()) {
    std::fprintf(stderr, "%s\n", std::string(settings.status().message()).c_str());
    return 1;
  }
  std::printf("experiment: nsga2, population %d, %d evaluations x %d episodes, %d test seeds, seed %llu\n",
              settings->population, settings->evaluations, settings->episodes_per_evaluation, settings->test_seeds,
              seed);

  std::vector<coordinator::ExperimentResult> first_of_thread_count;
  for (int threads : {1, 2}) {
    std::unique_ptr<neuroaction::problem::LocalEvaluator> evaluator =
        neuroaction::problem::LocalEvaluator::Create(settings->problem, threads).value();
    for (int r = 0; r < repetitions; ++r) {
      const double cpu_start = ProcessCpuSeconds();
      absl::StatusOr<coordinator::ExperimentResult> result = coordinator::RunExperiment(*settings, *evaluator);
      const double cpu_seconds = ProcessCpuSeconds() - cpu_start;
      if (!result.ok()) {
        std::fprintf(stderr, "%s\n", std::string(result.status().message()).c_str());
        return 1;
      }
      const double loop_seconds = result->history.back().seconds;
      const double test_seconds = result->wall_seconds - loop_seconds;
      const double training_episodes =
          static_cast<double>(result->evaluations) * settings->episodes_per_evaluation;
      std::printf(
          "threads %d  run %d  total %6.2f s (cpu %6.2f s)  loop %6.2f s (%5.0f evaluations/s, %6.0f episodes/s)  "
          "test re-evaluation %6.2f s (%zu policies x %d seeds)  front %zu  hv_train %.6g  hv_test %.6g\n",
          threads, r + 1, result->wall_seconds, cpu_seconds, loop_seconds, static_cast<double>(result->evaluations) / loop_seconds,
          training_episodes / loop_seconds, test_seconds, result->front.size(), settings->test_seeds,
          result->front.size(), result->hv_train, result->hv_test);
      if (r == 0) first_of_thread_count.push_back(*std::move(result));
    }
  }
  const bool same = SameFront(first_of_thread_count[0], first_of_thread_count[1]);
  std::printf("1 and 2 threads give the same front: %s\n", same ? "yes" : "NO");
  return same ? 0 : 1;
}
