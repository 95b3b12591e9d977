# The worker service through real neuroaction-worker processes on loopback.
# reflection.proto: the client half of gRPC's standard reflection protocol,
# for the tests' own calls (Debian's gRPC ships no .proto files); a binary
# using it must not link grpc++_reflection, which registers the same names.
set(TEST_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${TEST_PROTO_OUT}/tests/service)
add_library(neuroaction_test_grpc_protos reflection.proto)
target_link_libraries(neuroaction_test_grpc_protos PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(neuroaction_test_grpc_protos PUBLIC ${TEST_PROTO_OUT} ${TEST_PROTO_OUT}/tests/service)
protobuf_generate(TARGET neuroaction_test_grpc_protos LANGUAGE cpp PROTOC_OUT_DIR ${TEST_PROTO_OUT}/tests/service)
get_target_property(TEST_GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)
protobuf_generate(TARGET neuroaction_test_grpc_protos LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=${TEST_GRPC_CPP_PLUGIN}"
  PROTOC_OUT_DIR ${TEST_PROTO_OUT}/tests/service)

neuroaction_test(service_worker_process_test SOURCES worker_process_test.cc
  LIBS neuroaction_wire neuroaction_problem_local neuroaction_proto_services neuroaction_test_grpc_protos
    neuroaction_health_check)
add_dependencies(service_worker_process_test neuroaction-worker)
neuroaction_test(service_registration_test SOURCES registration_test.cc LIBS neuroaction_proto_services)
add_dependencies(service_registration_test neuroaction-worker)
neuroaction_test(service_problem_cache_test SOURCES problem_cache_test.cc LIBS neuroaction_service)
# Cluster security (TLS, mutual TLS, the bearer token, --insecure): the
# refusals of TransportSecurity, then real coordinator, worker, status and
# health processes with certificates made by openssl at test time.
neuroaction_test(service_transport_security_test SOURCES transport_security_test.cc
  LIBS neuroaction_transport_security)
neuroaction_test(service_cluster_security_test SOURCES cluster_security_test.cc
  LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
foreach(binary neuroaction-coordinator neuroaction-worker neuroaction-status neuroaction-health)
  if(TARGET ${binary})
    add_dependencies(service_cluster_security_test ${binary})
  endif()
endforeach()
