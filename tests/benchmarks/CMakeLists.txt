# Benchmark programs: plain executables that print figures (no timing
# assertions anywhere in the test suite). Binaries land in build/bin.
if(NOT NEUROACTION_BUILD_BENCHMARKS)
  return()
endif()

add_executable(bench_hypervolume bench_hypervolume.cc)
neuroaction_strict(bench_hypervolume)
target_link_libraries(bench_hypervolume PRIVATE neuroaction_metrics)

# MOEA library on the ZDT / DTLZ protocols (docs/benchmarks.md, "MOEA library").
add_executable(bench_moea bench_moea.cc)
neuroaction_strict(bench_moea)
target_link_libraries(bench_moea PRIVATE neuroaction_moea neuroaction_metrics absl::flags absl::flags_parse
  absl::str_format absl::strings)

# The paper's one-machine experiment on 1 and 2 threads (docs/benchmarks.md, "Experiment (one machine)").
add_executable(bench_experiment bench_experiment.cc)
neuroaction_strict(bench_experiment)
target_link_libraries(bench_experiment PRIVATE neuroaction_coordinator neuroaction_problem_local spdlog::spdlog)

# DIR/run.sqlite's size and commit time for long runs (docs/benchmarks.md, "Run store").
add_executable(bench_run_store bench_run_store.cc)
neuroaction_strict(bench_run_store)
target_link_libraries(bench_run_store PRIVATE neuroaction_coordinator neuroaction_cli absl::flags absl::strings)


# Policy forward pass and encoding (Google Benchmark).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_policy policy_benchmark.cc)
  neuroaction_strict(bench_policy)
  target_link_libraries(bench_policy PRIVATE neuroaction_policy benchmark::benchmark)
  # The wire's cost per candidate next to an evaluation (docs/benchmarks.md, "Wire encoding").
  add_executable(bench_wire wire_benchmark.cc)
  neuroaction_strict(bench_wire)
  target_include_directories(bench_wire PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_wire PRIVATE neuroaction_wire neuroaction_problem_local benchmark::benchmark)
endif()

# Distributed evaluation against embedded, with worker processes on loopback
# (docs/benchmarks.md, "Distributed evaluation").
add_executable(bench_distributed bench_distributed.cc)
neuroaction_strict(bench_distributed)
target_link_libraries(bench_distributed PRIVATE neuroaction_coordinator neuroaction_coordinator_remote
  neuroaction_problem_local neuroaction_wire neuroaction_policy absl::flags absl::flags_parse absl::strings
  spdlog::spdlog)
if(TARGET neuroaction-worker)
  add_dependencies(bench_distributed neuroaction-worker)
endif()

# Measured as shipped: the simulator link-time optimised (common/highway/CMakeLists.txt).
foreach(bench IN ITEMS bench_experiment bench_run_store bench_wire bench_distributed)
  if(TARGET ${bench})
    set_property(TARGET ${bench} PROPERTY NEUROACTION_LTO ON)
  endif()
endforeach()
