# `neuroaction`: the command-line tool over the simulator, the MOEA library,
# the metrics and the experiments.
add_executable(neuroaction
  main.cc
  flags.cc
  highway_command.cc
  moea_command.cc
  hv_command.cc
  stats_command.cc
  experiment_command.cc
  env_flags.cc
  report_command.cc
  select_command.cc
  drive_command.cc
)
# Each command's file keeps its own usage text and error helpers (kUsage,
# UsageError, Fail) in an anonymous namespace: compiled one file at a time.
set_property(TARGET neuroaction PROPERTY UNITY_BUILD OFF)
neuroaction_strict(neuroaction)
# The simulator link-time optimised (common/highway/CMakeLists.txt).
set_property(TARGET neuroaction PROPERTY NEUROACTION_LTO ON)
target_include_directories(neuroaction PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction PRIVATE
  neuroaction_report neuroaction_coordinator neuroaction_coordinator_remote neuroaction_evaluation_flags
  neuroaction_security_flags neuroaction_problem_local neuroaction_problem neuroaction_policy neuroaction_scenario neuroaction_render neuroaction_moea neuroaction_metrics neuroaction_io
  neuroaction_cli absl::flags absl::strings absl::status absl::statusor spdlog::spdlog
  nlohmann_json::nlohmann_json Threads::Threads)
