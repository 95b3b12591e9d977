# moea layer: the five MOEAs behind one ask/tell interface, variation
# operators, reference directions and the ZDT/DTLZ test problems.
add_library(neuroaction_moea
  algorithm.cc
  algorithm_registry.cc
  constrained_sort.cc
  crowding_distance.cc
  front_quality.cc
  hype.cc
  hype_fitness.cc
  hyperplane_normalization.cc
  memory_estimate.cc
  moead.cc
  moead_decomposition.cc
  moeadd.cc
  nsga2.cc
  nsga3.cc
  population_algorithm.cc
  problem_runner.cc
  problems.cc
  reference_directions.cc
  rng.cc
  state.cc
  tournament.cc
  variation.cc
)
neuroaction_strict(neuroaction_moea)
target_include_directories(neuroaction_moea PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_moea
  PUBLIC Eigen3::Eigen absl::status absl::statusor absl::strings neuroaction_proto_messages neuroaction_metrics neuroaction_random
  PRIVATE neuroaction_status neuroaction_io)
