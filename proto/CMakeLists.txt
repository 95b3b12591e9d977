# The wire and storage contract. Two libraries:
#   neuroaction_proto_messages  every message (libprotobuf only), for the
#                               MOEAs' saved state, the experiment config,
#                               the problem spec and the service messages;
#   neuroaction_proto_services  the gRPC stubs of the neuroaction.v1
#                               services (grpc++), for the coordinator, the
#                               worker and the status client only.
# protoc's import root is this folder (imports between .proto files are
# written relative to it, e.g. import "v1/problem.proto") and its output goes
# to gen/proto/, so our code always includes generated headers as
# "proto/<path>.pb.h" and "proto/<path>.grpc.pb.h".
set(NEUROACTION_MESSAGE_PROTOS
  moea_state.proto
  experiment.proto
  v1/problem.proto
)
set(NEUROACTION_SERVICE_PROTOS
  v1/evaluation.proto
  v1/coordinator.proto
)
set(PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${PROTO_OUT}/proto)
# The second directory serves the generated files' own includes.

add_library(neuroaction_proto_messages ${NEUROACTION_MESSAGE_PROTOS} ${NEUROACTION_SERVICE_PROTOS})
target_link_libraries(neuroaction_proto_messages PUBLIC protobuf::libprotobuf)
# protoc's output is written to be compiled file by file (CMakeLists.txt, unity builds).
set_property(TARGET neuroaction_proto_messages PROPERTY UNITY_BUILD OFF)
target_include_directories(neuroaction_proto_messages PUBLIC ${PROTO_OUT} ${PROTO_OUT}/proto)
protobuf_generate(TARGET neuroaction_proto_messages LANGUAGE cpp
  PROTOC_OUT_DIR ${PROTO_OUT}/proto)

if(NEUROACTION_SERVICE_PROTOS)
  add_library(neuroaction_proto_services ${NEUROACTION_SERVICE_PROTOS})
  target_link_libraries(neuroaction_proto_services PUBLIC neuroaction_proto_messages gRPC::grpc++)
  set_property(TARGET neuroaction_proto_services PROPERTY UNITY_BUILD OFF)
  get_target_property(GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)
  protobuf_generate(TARGET neuroaction_proto_services LANGUAGE grpc
    GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
    PLUGIN "protoc-gen-grpc=${GRPC_CPP_PLUGIN}"
    PROTOC_OUT_DIR ${PROTO_OUT}/proto)
endif()
