// Starting a gRPC server the way every NeuroAction process does: our
// services plus the standard grpc.health.v1.Health service (SERVING while
// the server runs, NOT_SERVING once it shuts down) and server reflection, so
// stock tools (grpcurl, grpc_health_probe, Kubernetes gRPC probes) can
// inspect a worker or coordinator without our .proto files; messages up to
// wire::kMaxMessageBytes either way. Plaintext or TLS as the credentials say
// (TransportSecurity::ForServer, common/service/transport_security.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/service/host_port.h"
#include "grpcpp/impl/service_type.h"
#include "common/service/transport_security.h"
#include "grpcpp/server.h"

namespace neuroaction::service {

struct RunningServer {
  std::unique_ptr<grpc::Server> server;
  // host:port actually bound: the port filled in when the listen address
  // asked for port 0.
  std::string address;
};

// `listen` is HOST:PORT ("127.0.0.1:0", "0.0.0.0:50051", "[::]:7000");
// InvalidArgument when it is not of that form, Unavailable when the port
// cannot be bound (or the TLS certificate and key cannot be used). The
// services must outlive the server.
absl::StatusOr<RunningServer> StartServer(const std::string& listen, const std::vector<grpc::Service*>& services,
                                          const ServerSecurity& security);

}  // namespace neuroaction::service
