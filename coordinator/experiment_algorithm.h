// Builds the configured MOEA for the driving problem through the algorithm
// registry (common/moea/algorithm_registry.h): bounds [lower, upper]^D, three
// objectives, the requested population (the registry's population rule:
// nsga3, moead and moeadd use the Das-Dennis set nearest it from below, 50 ->
// 45) and any algorithm_parameters overrides on top of the algorithm's
// published defaults. Algorithm::PopulationSize() of the result is the size
// actually used.
//
// `initial_population` becomes AlgorithmSetup::initial_population: empty for
// the algorithm's uniform draw, else PopulationSize() rows.
#pragma once

#include <cstdint>
#include <memory>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/moea/algorithm.h"
#include "coordinator/experiment_config.h"

namespace neuroaction::coordinator {

absl::StatusOr<std::unique_ptr<moea::Algorithm>> MakeExperimentAlgorithm(
    const ExperimentSettings& settings, uint64_t algorithm_seed, const Eigen::MatrixXd& initial_population);

}  // namespace neuroaction::coordinator
