# `neuroaction-health`: one grpc.health.v1 Check against a worker or
# coordinator, for container health checks and start-up scripts.
add_library(neuroaction_health_check health_check.cc)
neuroaction_strict(neuroaction_health_check)
target_include_directories(neuroaction_health_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_health_check
  PUBLIC neuroaction_transport_security absl::status absl::statusor absl::strings absl::time
  PRIVATE gRPC::grpc++ protobuf::libprotobuf)

add_executable(neuroaction-health main.cc)
neuroaction_strict(neuroaction-health)
target_link_libraries(neuroaction-health PRIVATE
  neuroaction_health_check neuroaction_security_flags neuroaction_cli absl::flags)
