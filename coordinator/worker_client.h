// The coordinator's end of one worker's neuroaction.v1.Worker service: a
// channel to its address and asynchronous Evaluate / GetInfo calls with
// deadlines, their outcome as an absl::Status. The channel reconnects on its
// own within a second or two of a worker coming back (short reconnect
// backoff), and never waits for a connection: a call to an unreachable
// worker fails at once (UNAVAILABLE), so the scheduler can move the batch.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/service/transport_security.h"
#include "proto/v1/evaluation.grpc.pb.h"

namespace grpc {
class Channel;
class ClientContext;
}  // namespace grpc

namespace neuroaction::coordinator {

// One Evaluate call: the caller fills `request`, reads `response` once done.
class EvaluateRpc {
 public:
  EvaluateRpc();
  ~EvaluateRpc();
  // Ends the call early with CANCELLED; safe from any thread, at any time.
  void Cancel();

  v1::EvaluateRequest request;
  v1::EvaluateResponse response;

 private:
  friend class WorkerClient;
  std::unique_ptr<grpc::ClientContext> context_;
};

class WorkerClient {
 public:
  // The channel is secured as `security` says (TLS, token).
  WorkerClient(const std::string& address, const service::TransportSecurity& security);
  ~WorkerClient();

  const std::string& address() const { return address_; }

  // Starts rpc's call; `done` runs once, on a gRPC thread (or on this one if
  // the call cannot start), with the outcome. `rpc` must stay alive until then.
  void Evaluate(EvaluateRpc& rpc, double timeout_seconds, std::function<void(absl::Status)> done);

  // The worker's protocol version, threads and id; the call's own state is
  // released before `done` runs.
  void GetInfo(double timeout_seconds, std::function<void(absl::StatusOr<v1::WorkerInfo>)> done);

 private:
  std::string address_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Worker::Stub> stub_;
};

}  // namespace neuroaction::coordinator
