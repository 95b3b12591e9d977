# coordinator: the experiment generation loop (a library, so the one-machine
# mode and a distributed coordinator share it) and the neuroaction-coordinator
# binary.
add_library(neuroaction_coordinator
  experiment_config.cc
  experiment_algorithm.cc
  front.cc
  generation_loop.cc
  interruptible_evaluator.cc
  experiment_run.cc
  experiment_output.cc
  morl_pg_run.cc
  suite_config.cc
  experiment_suite.cc
  sqlite_database.cc
  sqlite_run_store.cc
  run_directory_lock.cc
  run_directory.cc
)
neuroaction_strict(neuroaction_coordinator)
target_include_directories(neuroaction_coordinator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_coordinator
  PUBLIC neuroaction_problem neuroaction_baseline neuroaction_moea neuroaction_proto_messages neuroaction_metrics nlohmann_json::nlohmann_json
    absl::status absl::statusor
  PRIVATE neuroaction_policy neuroaction_scenario neuroaction_io neuroaction_status absl::strings spdlog::spdlog
    SQLite::SQLite3 protobuf::libprotobuf)

# The distributed mode: a problem::Evaluator on gRPC workers (scheduling,
# worker tracking, discovery) and the coordinator's own service
# (registration, heartbeat, status from a RunObserver). Separate from
# neuroaction_coordinator so that the generation loop never links gRPC.
add_library(neuroaction_coordinator_remote
  batch_scheduler.cc
  episode_chunks.cc
  worker_pool.cc
  worker_client.cc
  remote_evaluator.cc
  worker_discovery.cc
  coordinator_service.cc
  run_status.cc
  coordinator_server.cc
  run_evaluator.cc
)
neuroaction_strict(neuroaction_coordinator_remote)
target_include_directories(neuroaction_coordinator_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_coordinator_remote
  PUBLIC neuroaction_coordinator neuroaction_problem neuroaction_proto_services neuroaction_transport_security gRPC::grpc++
    Eigen3::Eigen absl::status absl::statusor
  PRIVATE neuroaction_service neuroaction_wire neuroaction_policy absl::strings absl::str_format spdlog::spdlog)

# The flags that choose a run's evaluator, shared by neuroaction-coordinator
# and `neuroaction experiment` (absl flags are process-wide: defined once).
add_library(neuroaction_evaluation_flags evaluation_flags.cc)
neuroaction_strict(neuroaction_evaluation_flags)
target_include_directories(neuroaction_evaluation_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_evaluation_flags PUBLIC neuroaction_coordinator_remote PRIVATE absl::flags absl::strings)

add_executable(neuroaction-coordinator main.cc)
neuroaction_strict(neuroaction-coordinator)
# The simulator link-time optimised (common/highway/CMakeLists.txt).
set_property(TARGET neuroaction-coordinator PROPERTY NEUROACTION_LTO ON)
target_link_libraries(neuroaction-coordinator PRIVATE
  neuroaction_coordinator neuroaction_coordinator_remote neuroaction_problem_local neuroaction_cli
  neuroaction_security_flags neuroaction_evaluation_flags absl::flags
  absl::strings spdlog::spdlog)

add_subdirectory(report)
