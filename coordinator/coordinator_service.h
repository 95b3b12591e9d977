// The coordinator's gRPC service (neuroaction.v1.Coordinator): workers
// started with --coordinator ADDR register and send heartbeats, anyone asks
// for the run's status (neuroaction-status). A worker that registers with an
// unspecified host (0.0.0.0:PORT, [::]:PORT: it listens everywhere) is
// reached at the address its request came from, on its port.
#pragma once

#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "common/service/bearer_token.h"
#include "coordinator/worker_registry.h"
#include "grpcpp/grpcpp.h"
#include "proto/v1/coordinator.grpc.pb.h"

namespace neuroaction::coordinator {

class CoordinatorService final : public v1::Coordinator::Service {
 public:
  // `registry` may be null: the run evaluates in this process and takes no
  // workers (registration is refused). `status` builds GetStatus's answer.
  // Every call must pass `token` first (UNAUTHENTICATED otherwise).
  CoordinatorService(std::string run_id, WorkerRegistry* registry, std::function<v1::RunStatus()> status,
                     service::BearerTokenCheck token = {});

  grpc::Status RegisterWorker(grpc::ServerContext* context, const v1::RegisterWorkerRequest* request,
                              v1::RegisterWorkerResponse* response) override;
  grpc::Status Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest* request,
                         v1::HeartbeatResponse* response) override;
  grpc::Status GetStatus(grpc::ServerContext* context, const v1::StatusRequest* request,
                         v1::RunStatus* response) override;

 private:
  const std::string run_id_;
  WorkerRegistry* registry_;
  std::function<v1::RunStatus()> status_;
  const service::BearerTokenCheck token_;
};

// The address at which to reach a worker that registered `address` from
// `peer` (gRPC's "ipv4:IP:PORT" / "ipv6:[IP]:PORT"): `address` itself unless
// its host is unspecified or empty, then the peer's IP with its port.
// InvalidArgument for an address without a port.
absl::StatusOr<std::string> ReachableWorkerAddress(const std::string& address, const std::string& peer);

}  // namespace neuroaction::coordinator
