#include "coordinator/coordinator_server.h"

#include <chrono>
#include <utility>

#include "common/service/grpc_server.h"
#include "grpcpp/server.h"

namespace neuroaction::coordinator {

CoordinatorServer::CoordinatorServer(const std::string& run_id, const RunStatusBoard& board, RemoteEvaluator* remote,
                                     const service::BearerTokenCheck& token)
    : service_(
          run_id, remote,
          [&board, remote] {
            v1::RunStatus status = board.Snapshot(remote != nullptr && remote->waiting_for_workers());
            if (remote != nullptr) {
              for (v1::WorkerStatus& worker : remote->WorkerStatuses()) *status.add_workers() = std::move(worker);
            }
            return status;
          },
          token) {}

absl::StatusOr<std::unique_ptr<CoordinatorServer>> CoordinatorServer::Start(const std::string& listen,
                                                                            const service::ServerSecurity& security,
                                                                            const std::string& run_id,
                                                                            const RunStatusBoard& board,
                                                                            RemoteEvaluator* remote) {
  std::unique_ptr<CoordinatorServer> server(new CoordinatorServer(run_id, board, remote, security.token));
  absl::StatusOr<service::RunningServer> running = service::StartServer(listen, {&server->service_}, security);
  if (!running.ok()) return running.status();
  server->server_ = std::move(running->server);
  server->address_ = running->address;
  return server;
}

CoordinatorServer::~CoordinatorServer() {
  if (server_) {
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
    server_->Wait();
  }
}

}  // namespace neuroaction::coordinator
