// A worker's membership in a running experiment (neuroaction-worker
// --coordinator ADDR): register with the coordinator, then heartbeat at the
// interval it asks for. When the coordinator says it does not know this
// worker (it dropped it, or restarted) the worker registers again at once;
// when the coordinator cannot be reached, the worker retries registering
// (1 s, doubling up to 10 s) until it answers again. Every change is logged.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/service/transport_security.h"
#include "proto/v1/coordinator.grpc.pb.h"

namespace neuroaction::service {

struct RegistrationOptions {
  std::string coordinator;  // the coordinator's HOST:PORT (any gRPC target)
  std::string address;      // where the coordinator reaches this worker
  int threads = 1;
  std::string worker_id;
  // Deadline of each RegisterWorker / Heartbeat call.
  double rpc_timeout_seconds = 5;
  // TLS and token of the channel to the coordinator.
  TransportSecurity security;
};

class RegistrationClient {
 public:
  // Starts registering in a background thread.
  explicit RegistrationClient(RegistrationOptions options);
  ~RegistrationClient();
  RegistrationClient(const RegistrationClient&) = delete;
  RegistrationClient& operator=(const RegistrationClient&) = delete;

  // Stops the thread, cancelling a call in progress; idempotent.
  void Stop();

 private:
  void Run();
  // Waits up to `seconds`; false once Stop() was called.
  bool Sleep(double seconds);
  bool Register(double* heartbeat_interval);
  // false: register again.
  bool Heartbeat(double heartbeat_interval);
  // Makes `context` the call Stop() cancels (null: none); false when
  // stopping already.
  bool SetActiveCall(grpc::ClientContext* context);

  const RegistrationOptions options_;
  std::unique_ptr<v1::Coordinator::Stub> stub_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  grpc::ClientContext* active_call_ = nullptr;
  std::thread thread_;
};

}  // namespace neuroaction::service
