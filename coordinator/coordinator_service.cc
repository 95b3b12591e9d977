#include "coordinator/coordinator_service.h"

#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/service/grpc_server.h"
#include "common/service/status_conversion.h"
#include "common/wire/request_validation.h"
#include "coordinator/log_text.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
absl::StatusOr<std::string> ReachableWorkerAddress(const std::string& address, const std::string& peer) {
  std::string host;
  int port = 0;
  if (absl::Status s = service::SplitHostPort(address, &host, &port); !s.ok() || port == 0) {
    return absl::InvalidArgumentError(absl::StrCat("registered address '", address,
                                                   "': expected HOST:PORT with a port, the worker's --listen address"));
  }
  if (host != "0.0.0.0" && host != "[::]" && host != "[::0]") return address;
  // gRPC writes peers as ipv4:1.2.3.4:5678 or ipv6:[::1]:5678.
  std::string peer_host;
  int peer_port = 0;
  if (!(absl::StartsWith(peer, "ipv4:") || absl::StartsWith(peer, "ipv6:")) ||
      !service::SplitHostPort(peer.substr(5), &peer_host, &peer_port).ok()) {
    return absl::InvalidArgumentError(absl::StrCat("registered address '", address, "' names no host and the request came from '",
                                                   peer, "': register with a reachable HOST:PORT"));
  }
  return absl::StrCat(peer_host, ":", port);
}

CoordinatorService::CoordinatorService(std::string run_id, WorkerRegistry* registry,
                                       std::function<v1::RunStatus()> status, service::BearerTokenCheck token)
    : run_id_(std::move(run_id)), registry_(registry), status_(std::move(status)), token_(std::move(token)) {}

grpc::Status CoordinatorService::RegisterWorker(grpc::ServerContext* context, const v1::RegisterWorkerRequest* request,
                                                v1::RegisterWorkerResponse* response) {
  if (grpc::Status denied = token_.Check(*context); !denied.ok()) return denied;
  if (absl::Status version = wire::CheckProtocolVersion(request->protocol_version()); !version.ok()) {
    spdlog::warn("refused a worker registering as {}: {}", request->address(), std::string(version.message()));
    return service::ToGrpcStatus(version);
  }
  if (registry_ == nullptr) {
    return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION,
                        "this coordinator evaluates in its own process (embedded mode) and takes no workers; "
                        "start it with --workers to use remote workers");
  }
  absl::StatusOr<std::string> address = ReachableWorkerAddress(request->address(), context->peer());
  if (!address.ok()) return service::ToGrpcStatus(address.status());
  spdlog::info("worker {} registers ({}, id {})", *address, Counted(request->threads(), "thread"),
               request->worker_id());
  registry_->AddWorker(*address, WorkerOrigin::kRegistered);
  response->set_run_id(run_id_);
  response->set_heartbeat_interval_seconds(registry_->heartbeat_interval_seconds());
  return grpc::Status::OK;
}

grpc::Status CoordinatorService::Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest* request,
                                           v1::HeartbeatResponse* response) {
  if (grpc::Status denied = token_.Check(*context); !denied.ok()) return denied;
  if (registry_ == nullptr) {
    response->set_registered(false);
    return grpc::Status::OK;
  }
  absl::StatusOr<std::string> address = ReachableWorkerAddress(request->address(), context->peer());
  if (!address.ok()) return service::ToGrpcStatus(address.status());
  response->set_registered(registry_->Heartbeat(*address));
  return grpc::Status::OK;
}

grpc::Status CoordinatorService::GetStatus(grpc::ServerContext* context, const v1::StatusRequest*,
                                           v1::RunStatus* response) {
  if (grpc::Status denied = token_.Check(*context); !denied.ok()) return denied;
  *response = status_();
  return grpc::Status::OK;
}

}  // namespace neuroaction::coordinator
