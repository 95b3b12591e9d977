neuroaction_test(coordinator_config_test SOURCES experiment_config_test.cc LIBS neuroaction_coordinator)
neuroaction_test(coordinator_loop_test SOURCES generation_loop_test.cc LIBS neuroaction_coordinator neuroaction_problem_local)
neuroaction_test(coordinator_run_observer_test SOURCES run_observer_test.cc
  LIBS neuroaction_coordinator neuroaction_problem_local)
neuroaction_test(coordinator_run_store_test SOURCES sqlite_run_store_test.cc LIBS neuroaction_coordinator)
# Runs the real binary as a subprocess (NEUROACTION_BIN_DIR).
neuroaction_test(coordinator_binary_test SOURCES coordinator_binary_test.cc LIBS nlohmann_json::nlohmann_json)
# Kills the real binary mid-run and resumes it; reads run.sqlite directly.
neuroaction_test(coordinator_resume_test SOURCES coordinator_resume_test.cc
  LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
# --out, --overwrite, --resume and the lock file through the real binary.
neuroaction_test(coordinator_run_directory_test SOURCES run_directory_test.cc LIBS nlohmann_json::nlohmann_json)
if(TARGET neuroaction-coordinator)
  add_dependencies(coordinator_binary_test neuroaction-coordinator)
  add_dependencies(coordinator_resume_test neuroaction-coordinator)
  add_dependencies(coordinator_run_directory_test neuroaction-coordinator)
endif()
neuroaction_test(coordinator_morl_pg_run_test SOURCES morl_pg_run_test.cc LIBS neuroaction_coordinator neuroaction_problem_local neuroaction_io neuroaction_policy)
neuroaction_test(coordinator_suite_config_test SOURCES suite_config_test.cc LIBS neuroaction_coordinator)
neuroaction_test(coordinator_experiment_suite_test SOURCES experiment_suite_test.cc LIBS neuroaction_coordinator neuroaction_problem_local neuroaction_io)
neuroaction_test(coordinator_batch_scheduler_test SOURCES batch_scheduler_test.cc LIBS neuroaction_coordinator_remote)
neuroaction_test(coordinator_episode_chunks_test SOURCES episode_chunks_test.cc LIBS neuroaction_coordinator_remote neuroaction_problem)
neuroaction_test(coordinator_run_status_test SOURCES run_status_test.cc LIBS neuroaction_coordinator_remote)
neuroaction_test(coordinator_worker_pool_test SOURCES worker_pool_test.cc LIBS neuroaction_coordinator_remote)
neuroaction_test(coordinator_worker_discovery_test SOURCES worker_discovery_test.cc LIBS neuroaction_coordinator_remote)
# Against real neuroaction-worker processes (NEUROACTION_BIN_DIR).
neuroaction_test(coordinator_remote_evaluator_test SOURCES remote_evaluator_test.cc
  LIBS neuroaction_coordinator_remote neuroaction_problem_local)
if(TARGET neuroaction-worker)
  add_dependencies(coordinator_remote_evaluator_test neuroaction-worker)
endif()
# The distributed mode end to end: neuroaction-coordinator, neuroaction-worker
# and neuroaction-status as real processes on loopback (and, where network
# namespaces can be made, on veth links between them).
neuroaction_test(coordinator_distributed_test SOURCES distributed_test.cc
  LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
neuroaction_test(coordinator_netns_test SOURCES netns_test.cc LIBS nlohmann_json::nlohmann_json SQLite::SQLite3
  RESOURCE_LOCK netns)
# Many short suite runs on workers under a seeded schedule of kills, restarts,
# freezes and link cuts (about a minute per test; NEUROACTION_SOAK_RUNS for
# the long soak). The lock keeps the two soaks and the netns test apart: each
# wants the machine's two cores, and they share the 10.x veth subnets.
neuroaction_test(coordinator_soak_test SOURCES soak_test.cc LIBS nlohmann_json::nlohmann_json SQLite::SQLite3
  RESOURCE_LOCK netns TIMEOUT 240)
foreach(binary neuroaction neuroaction-coordinator neuroaction-worker neuroaction-status)
  if(TARGET ${binary})
    # The ThreadSanitizer stage runs coordinator_distributed_test without its
    # one `neuroaction experiment` test (tests/tsan/run.sh) and so builds no
    # neuroaction CLI: its report and render libraries would double the
    # stage's build.
    if(NOT (NEUROACTION_TSAN AND binary STREQUAL "neuroaction"))
      add_dependencies(coordinator_distributed_test ${binary})
    endif()
    add_dependencies(coordinator_netns_test ${binary})
    add_dependencies(coordinator_soak_test ${binary})
  endif()
endforeach()
