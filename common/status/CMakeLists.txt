# status (ground floor, header only): RETURN_IF_ERROR / ASSIGN_OR_RETURN for
# code that returns absl::Status or absl::StatusOr.
add_library(neuroaction_status INTERFACE)
target_include_directories(neuroaction_status INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_status INTERFACE absl::status absl::statusor)
