# neuroaction-status: a running coordinator's status (its GetStatus RPC) as a
# table or as the JSON object README.md documents.
add_library(neuroaction_status_report status_report.cc)
neuroaction_strict(neuroaction_status_report)
target_include_directories(neuroaction_status_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_status_report
  PUBLIC neuroaction_proto_messages nlohmann_json::nlohmann_json
  PRIVATE absl::strings absl::str_format)

add_executable(neuroaction-status main.cc)
neuroaction_strict(neuroaction-status)
target_link_libraries(neuroaction-status PRIVATE
  neuroaction_status_report neuroaction_cli neuroaction_security_flags neuroaction_proto_services gRPC::grpc++ absl::flags absl::strings)
