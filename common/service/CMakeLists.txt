# service: the gRPC side of NeuroAction that both binaries share: starting a
# server with the standard health and reflection services, the worker's
# evaluation service (neuroaction.v1.Worker), and the worker's registration
# with a coordinator. Conversions between messages and our types live in
# common/wire; this layer only serves and calls.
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
  PUBLIC neuroaction_wire neuroaction_problem neuroaction_problem_local neuroaction_proto_services gRPC::grpc++
    absl::status absl::statusor
  PRIVATE gRPC::grpc++_reflection neuroaction_policy absl::strings spdlog::spdlog)
