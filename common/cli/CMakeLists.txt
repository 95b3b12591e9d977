# Command-line plumbing shared by every binary (neuroaction,
# neuroaction-coordinator, neuroaction-worker, neuroaction-status).
add_library(neuroaction_cli command_line.cc)
neuroaction_strict(neuroaction_cli)
target_include_directories(neuroaction_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_cli PUBLIC absl::flags absl::status PRIVATE absl::flags_reflection absl::strings)
