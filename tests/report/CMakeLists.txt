neuroaction_test(report_selection_test SOURCES front_selection_test.cc LIBS neuroaction_report)
neuroaction_test(report_tables_test SOURCES result_tables_test.cc LIBS neuroaction_report neuroaction_io)
# Runs the real binaries as subprocesses (NEUROACTION_BIN_DIR) on a small study.
neuroaction_test(report_cli_test SOURCES report_cli_test.cc
  LIBS neuroaction_report neuroaction_metrics neuroaction_render neuroaction_io nlohmann_json::nlohmann_json)
if(TARGET neuroaction AND TARGET neuroaction-coordinator)
  add_dependencies(report_cli_test neuroaction neuroaction-coordinator)
endif()
# Every objective set through a short run, the stored run, select and the report.
neuroaction_test(report_objective_sets_test SOURCES objective_sets_test.cc
  LIBS neuroaction_report neuroaction_coordinator neuroaction_problem_local neuroaction_io neuroaction_metrics)
