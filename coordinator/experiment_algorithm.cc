#include "coordinator/experiment_algorithm.h"

#include "absl/strings/str_cat.h"
#include "common/moea/algorithm_registry.h"
#include "common/policy/architecture.h"
#include "common/problem/objectives.h"

namespace neuroaction::coordinator {

absl::StatusOr<std::unique_ptr<moea::Algorithm>> MakeExperimentAlgorithm(
    const ExperimentSettings& settings, uint64_t algorithm_seed, const Eigen::MatrixXd& initial_population) {
  const int64_t dimension = policy::ParameterCount(settings.problem.architecture);
  moea::AlgorithmSetup setup;
  setup.bounds.lower = Eigen::VectorXd::Constant(dimension, settings.lower_bound);
  setup.bounds.upper = Eigen::VectorXd::Constant(dimension, settings.upper_bound);
  setup.num_objectives = static_cast<int>(settings.reference_point.size());
  setup.population_size = settings.population;
  setup.seed = algorithm_seed;
  setup.initial_population = initial_population;
  absl::StatusOr<std::unique_ptr<moea::Algorithm>> algorithm =
      moea::MakeAlgorithm(settings.algorithm, setup, settings.algorithm_parameters);
  if (!algorithm.ok()) {
    return absl::Status(algorithm.status().code(),
                        absl::StrCat("algorithm ", settings.algorithm, ": ", algorithm.status().message()));
  }
  return algorithm;
}

}  // namespace neuroaction::coordinator
