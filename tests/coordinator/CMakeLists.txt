neuroaction_test(coordinator_config_test SOURCES experiment_config_test.cc LIBS neuroaction_coordinator)
neuroaction_test(coordinator_loop_test SOURCES generation_loop_test.cc LIBS neuroaction_coordinator)
# Runs the real binary as a subprocess (NEUROACTION_BIN_DIR).
neuroaction_test(coordinator_binary_test SOURCES coordinator_binary_test.cc LIBS nlohmann_json::nlohmann_json)
if(TARGET neuroaction-coordinator)
  add_dependencies(coordinator_binary_test neuroaction-coordinator)
endif()
neuroaction_test(coordinator_morl_pg_run_test SOURCES morl_pg_run_test.cc LIBS neuroaction_coordinator neuroaction_io neuroaction_policy)
