# coordinator: the experiment generation loop (a library, so the one-machine
# mode and a distributed coordinator share it) and the neuroaction-coordinator
# binary.
add_library(neuroaction_coordinator
  experiment_config.cc
  experiment_algorithm.cc
  front.cc
  generation_loop.cc
  experiment_run.cc
  experiment_output.cc
  morl_pg_run.cc
  suite_config.cc
  experiment_suite.cc
)
neuroaction_strict(neuroaction_coordinator)
target_include_directories(neuroaction_coordinator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_coordinator
  PUBLIC neuroaction_problem neuroaction_baseline neuroaction_moea neuroaction_proto_messages neuroaction_metrics nlohmann_json::nlohmann_json
    absl::status absl::statusor
  PRIVATE neuroaction_policy neuroaction_scenario neuroaction_io absl::strings spdlog::spdlog)

add_executable(neuroaction-coordinator main.cc)
neuroaction_strict(neuroaction-coordinator)
target_link_libraries(neuroaction-coordinator PRIVATE
  neuroaction_coordinator neuroaction_problem_local neuroaction_cli absl::flags absl::strings
  spdlog::spdlog)

add_subdirectory(report)
