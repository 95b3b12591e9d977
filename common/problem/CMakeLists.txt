# problem layer: the driving task as a multi-objective black-box problem, the
# part every side needs (the coordinator, a worker, a status client): the
# problem spec, the objectives of an episode's reward sums, the episode seeds
# and the Evaluator interface. It does not run the simulator; local/ does.
add_library(neuroaction_problem
  seed_derivation.cc
  objectives.cc
  objective_set.cc
  problem_spec.cc
  problem_spec_hash.cc
)
neuroaction_strict(neuroaction_problem)
target_include_directories(neuroaction_problem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_problem
  PUBLIC neuroaction_highway neuroaction_policy Eigen3::Eigen absl::status absl::statusor
  PRIVATE neuroaction_scenario absl::strings nlohmann_json::nlohmann_json)

add_subdirectory(local)
