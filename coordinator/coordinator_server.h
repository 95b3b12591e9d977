// What the coordinator serves on --listen HOST:PORT: its own service
// (registration, heartbeat, status: coordinator_service.h) with the standard
// health and reflection services (common/service/grpc_server.h). GetStatus
// answers with the run's status board and, in the distributed mode, the
// remote evaluator's workers.
#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/service/transport_security.h"
#include "coordinator/coordinator_service.h"
#include "coordinator/remote_evaluator.h"
#include "coordinator/run_status.h"

namespace grpc {
class Server;
}  // namespace grpc

namespace neuroaction::coordinator {

class CoordinatorServer {
 public:
  // `board` and `remote` (null in the embedded mode: registration is then
  // refused) must outlive the server. `security`: TLS and the token its
  // service requires (TransportSecurity::ForServer of `listen`).
  static absl::StatusOr<std::unique_ptr<CoordinatorServer>> Start(const std::string& listen,
                                                                  const service::ServerSecurity& security,
                                                                  const std::string& run_id,
                                                                  const RunStatusBoard& board,
                                                                  RemoteEvaluator* remote);
  // Stops serving (calls in progress get a moment to finish).
  ~CoordinatorServer();

  // The address actually bound (the port filled in for port 0).
  const std::string& address() const { return address_; }

 private:
  CoordinatorServer(const std::string& run_id, const RunStatusBoard& board, RemoteEvaluator* remote,
                    const service::BearerTokenCheck& token);

  CoordinatorService service_;
  std::unique_ptr<grpc::Server> server_;
  std::string address_;
};

}  // namespace neuroaction::coordinator
