# service: the gRPC side of NeuroAction that both binaries share: starting a
# server with the standard health and reflection services, the worker's
# evaluation service (neuroaction.v1.Worker), and the worker's registration
# with a coordinator. Conversions between messages and our types live in
# common/wire; this layer only serves and calls.
#
# neuroaction_transport_security: TLS credentials, channels and the bearer
# token for every process (also neuroaction-health, which needs nothing else
# of this layer); neuroaction_security_flags: the flags that configure it.
add_library(neuroaction_transport_security host_port.cc bearer_token.cc transport_security.cc)
neuroaction_strict(neuroaction_transport_security)
target_include_directories(neuroaction_transport_security PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_transport_security
  PUBLIC gRPC::grpc++ absl::status absl::statusor absl::strings
  PRIVATE neuroaction_io spdlog::spdlog)

add_library(neuroaction_security_flags security_flags.cc)
neuroaction_strict(neuroaction_security_flags)
target_include_directories(neuroaction_security_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neuroaction_security_flags PUBLIC neuroaction_transport_security PRIVATE absl::flags)

add_library(neuroaction_service
  status_conversion.cc
  grpc_server.cc
  problem_cache.cc
  worker_service.cc
  registration_client.cc
)
neuroaction_strict(neuroaction_service)
target_include_directories(neuroaction_service PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(neuroaction_service PRIVATE NEUROACTION_VERSION="${PROJECT_VERSION}")
target_link_libraries(neuroaction_service
  PUBLIC neuroaction_transport_security neuroaction_wire neuroaction_problem neuroaction_problem_local
    neuroaction_proto_services gRPC::grpc++
    absl::status absl::statusor
  PRIVATE gRPC::grpc++_reflection neuroaction_policy absl::strings spdlog::spdlog)
