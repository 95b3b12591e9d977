# Golden-file schema and highway-env config dicts over the simulator.
add_library(neuroaction_scenario config_json.cc env_config_fields.cc json_fields.cc scene_json.cc)
neuroaction_strict(neuroaction_scenario)
target_include_directories(neuroaction_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_scenario PUBLIC neuroaction_highway neuroaction_io nlohmann_json::nlohmann_json
  absl::status absl::statusor absl::strings)
