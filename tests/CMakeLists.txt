include(GoogleTest)
# Test data (golden scenarios recorded from the real highway-env) lives in
# tests/data; tests receive its path through this definition.
set(NEUROACTION_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The tests of the concurrent parts (thread pool, evaluators, coordinator,
# worker) that the ThreadSanitizer stage of CI runs (tests/tsan/run.sh): their
# tests carry the ctest label "tsan" and the target neuroaction_tsan_tests
# builds them with the binaries they start. The one place they are chosen
# (the few test cases left out: tests/tsan/run.sh).
set(NEUROACTION_TSAN_TESTS
  problem_thread_pool_test problem_local_evaluator_test
  coordinator_batch_scheduler_test coordinator_worker_pool_test coordinator_run_status_test
  coordinator_remote_evaluator_test coordinator_distributed_test
  service_problem_cache_test service_registration_test service_worker_process_test)
add_custom_target(neuroaction_tsan_tests)

# neuroaction_test(name SOURCES ... LIBS ...): one GoogleTest binary, tests discovered for ctest.
function(neuroaction_test name)
  # RESOURCE_LOCK: tests that share a machine-wide resource (podman's image
  # store, network namespaces) and so must not run at the same time under
  # ctest -j. TIMEOUT: seconds per test (default 600).
  cmake_parse_arguments(T "" "RESOURCE_LOCK;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  neuroaction_strict(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NEUROACTION_TEST_DATA_DIR="${NEUROACTION_TEST_DATA_DIR}"
    NEUROACTION_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(properties TIMEOUT ${T_TIMEOUT})
  if(T_RESOURCE_LOCK)
    list(APPEND properties RESOURCE_LOCK ${T_RESOURCE_LOCK})
  endif()
  if(NEUROACTION_SANITIZE)
    # print_suppressions=0: the summary of matched suppressions would end up in
    # the stderr that tests compare exactly.
    list(APPEND properties ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lsan.supp:print_suppressions=0")
  endif()
  if(name IN_LIST NEUROACTION_TSAN_TESTS)
    list(APPEND properties LABELS tsan)
    add_dependencies(neuroaction_tsan_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_subdirectory(baseline)
add_subdirectory(benchmarks)
add_subdirectory(cli)
add_subdirectory(coordinator)
add_subdirectory(deploy)
add_subdirectory(fuzz)
add_subdirectory(highway)
add_subdirectory(io)
add_subdirectory(metrics)
add_subdirectory(moea)
add_subdirectory(policy)
add_subdirectory(problem)
add_subdirectory(random)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(scenario)
add_subdirectory(service)
add_subdirectory(status)
add_subdirectory(wire)
