#include "common/moea/problem_runner.h"

#include "absl/strings/str_cat.h"

namespace neuroaction::moea {

absl::Status RunGenerations(Algorithm& algorithm, const TestProblem& problem, int generations) {
  if (generations < 0) return absl::InvalidArgumentError(absl::StrCat("generations is ", generations, ", expected >= 0"));
  for (int g = 0; g < generations; ++g) {
    absl::StatusOr<DecisionMatrix> batch = algorithm.Ask();
    if (!batch.ok()) return batch.status();
    absl::StatusOr<ObjectiveMatrix> objectives = problem.Evaluate(*batch);
    if (!objectives.ok()) return objectives.status();
    if (absl::Status s = algorithm.Tell(*batch, Evaluations{*std::move(objectives), {}}); !s.ok()) return s;
  }
  return absl::OkStatus();
}

AlgorithmSetup SetupFor(const TestProblem& problem, int population_size, uint64_t seed) {
  AlgorithmSetup setup;
  setup.bounds = problem.VariableBounds();
  setup.num_objectives = problem.NumObjectives();
  setup.population_size = population_size;
  setup.seed = seed;
  return setup;
}

}  // namespace neuroaction::moea
