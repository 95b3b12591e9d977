# Fuzz targets of the parsers of external input (README "Fuzzing"). Each
# target is one file defining LLVMFuzzerTestOneInput over the real library
# entry point. In the normal build it links replay_main.cc and ctest runs it
# over its seed corpus, corpus/<target>/, so every crash ever found stays a
# regression test. With -DNEUROACTION_FUZZ=ON (clang) it is a libFuzzer
# binary instead, instrumented with ASan and UBSan (tests/fuzz/run.sh).
set(NEUROACTION_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# neuroaction_fuzz_target(name LIBS ...): name.cc -> bin/name, with a ctest
# test fuzz_corpus.<name> running it over corpus/<name>/.
function(neuroaction_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  set(corpus ${NEUROACTION_FUZZ_CORPUS_DIR}/${name})
  if(NEUROACTION_FUZZ)
    add_executable(${name} ${name}.cc)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # libFuzzer runs the corpus once and stops (-runs=0 fuzzes nothing).
    add_test(NAME fuzz_corpus.${name} COMMAND ${name} -runs=0 ${corpus})
  else()
    add_executable(${name} ${name}.cc replay_main.cc)
    add_test(NAME fuzz_corpus.${name} COMMAND ${name} ${corpus})
  endif()
  neuroaction_strict(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  set_tests_properties(fuzz_corpus.${name} PROPERTIES TIMEOUT 300)
  if(NEUROACTION_SANITIZE OR NEUROACTION_FUZZ)
    set_tests_properties(fuzz_corpus.${name} PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
  endif()
endfunction()

neuroaction_fuzz_target(env_config_fuzzer LIBS neuroaction_scenario neuroaction_highway neuroaction_io)
neuroaction_fuzz_target(experiment_config_fuzzer LIBS neuroaction_coordinator)
neuroaction_fuzz_target(scenario_fuzzer LIBS neuroaction_scenario)
neuroaction_fuzz_target(scenario_gzip_fuzzer LIBS neuroaction_scenario neuroaction_io)
neuroaction_fuzz_target(safetensors_fuzzer LIBS neuroaction_policy)
neuroaction_fuzz_target(objective_csv_fuzzer LIBS neuroaction_metrics)
neuroaction_fuzz_target(sample_fuzzer LIBS neuroaction_metrics)
neuroaction_fuzz_target(worker_request_fuzzer LIBS neuroaction_service neuroaction_wire gRPC::grpc++ spdlog::spdlog)

# The fuzz targets, for `cmake --build build-fuzz --target neuroaction_fuzz_targets`.
add_custom_target(neuroaction_fuzz_targets DEPENDS
  env_config_fuzzer experiment_config_fuzzer scenario_fuzzer scenario_gzip_fuzzer safetensors_fuzzer
  objective_csv_fuzzer sample_fuzzer worker_request_fuzzer)

# The generator of the binary seeds (safetensors files, EvaluateRequests).
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cc)
neuroaction_strict(fuzz_make_seeds)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_make_seeds PRIVATE neuroaction_wire neuroaction_problem neuroaction_policy)
