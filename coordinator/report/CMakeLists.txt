# report: reading stored run and study directories back, choosing and driving
# front policies, Tables 1-2, gnuplot figures and the report documents.
add_library(neuroaction_report
  run_directory.cc
  study_directory.cc
  front_selection.cc
  policy_drive.cc
  result_tables.cc
  budget_comparison.cc
  paper_results.cc
  study_plots.cc
  report_document.cc
  study_report.cc
)
neuroaction_strict(neuroaction_report)
target_include_directories(neuroaction_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_report
  PUBLIC neuroaction_problem neuroaction_problem_local neuroaction_policy Eigen3::Eigen absl::status absl::statusor nlohmann_json::nlohmann_json
  PRIVATE neuroaction_coordinator neuroaction_render neuroaction_metrics neuroaction_io absl::strings spdlog::spdlog)
