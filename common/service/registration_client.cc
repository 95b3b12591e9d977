#include "common/service/registration_client.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "grpcpp/client_context.h"
#include "proto/v1/evaluation.pb.h"
#include "spdlog/spdlog.h"

namespace neuroaction::service {
namespace {

constexpr double kFirstRetrySeconds = 1;
constexpr double kMaxRetrySeconds = 10;
// Bounds on the interval a coordinator may ask for.
constexpr double kMinHeartbeatSeconds = 0.05;
constexpr double kMaxHeartbeatSeconds = 60;

void SetDeadline(grpc::ClientContext& context, double seconds) {
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(seconds)));
}

}  // namespace

RegistrationClient::RegistrationClient(RegistrationOptions options)
    : options_(std::move(options)),
      stub_(v1::Coordinator::NewStub(options_.security.MakeChannel(options_.coordinator))),
      thread_([this] { Run(); }) {}

RegistrationClient::~RegistrationClient() { Stop(); }

void RegistrationClient::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    if (active_call_ != nullptr) active_call_->TryCancel();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool RegistrationClient::Sleep(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  return !wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stopping_; });
}

bool RegistrationClient::SetActiveCall(grpc::ClientContext* context) {
  std::lock_guard<std::mutex> lock(mutex_);
  active_call_ = context;
  return !stopping_;
}

bool RegistrationClient::Register(double* heartbeat_interval) {
  v1::RegisterWorkerRequest request;
  request.set_protocol_version(v1::PROTOCOL_VERSION);
  request.set_address(options_.address);
  request.set_threads(options_.threads);
  request.set_worker_id(options_.worker_id);
  v1::RegisterWorkerResponse response;
  grpc::ClientContext context;
  SetDeadline(context, options_.rpc_timeout_seconds);
  if (!SetActiveCall(&context)) return false;
  const grpc::Status status = stub_->RegisterWorker(&context, request, &response);
  SetActiveCall(nullptr);
  if (status.error_code() == grpc::StatusCode::CANCELLED) return false;  // by Stop()
  if (!status.ok()) {
    spdlog::warn("cannot register with coordinator {}: {}", options_.coordinator, status.error_message());
    return false;
  }
  double interval = response.heartbeat_interval_seconds();
  if (!(interval > 0)) interval = 5;
  *heartbeat_interval = std::clamp(interval, kMinHeartbeatSeconds, kMaxHeartbeatSeconds);
  spdlog::info("registered with coordinator {} (run {}) as {} at {}; heartbeat every {} s", options_.coordinator,
               response.run_id(), options_.worker_id, options_.address, *heartbeat_interval);
  return true;
}

bool RegistrationClient::Heartbeat(double heartbeat_interval) {
  v1::HeartbeatRequest request;
  request.set_worker_id(options_.worker_id);
  request.set_address(options_.address);
  v1::HeartbeatResponse response;
  grpc::ClientContext context;
  SetDeadline(context, std::min(options_.rpc_timeout_seconds, std::max(heartbeat_interval, 1.0)));
  if (!SetActiveCall(&context)) return false;
  const grpc::Status status = stub_->Heartbeat(&context, request, &response);
  SetActiveCall(nullptr);
  if (status.error_code() == grpc::StatusCode::CANCELLED) return false;  // by Stop()
  if (!status.ok()) {
    spdlog::warn("heartbeat to coordinator {} failed: {}; registering again once it answers", options_.coordinator,
                 status.error_message());
    return false;
  }
  if (!response.registered()) {
    spdlog::info("coordinator {} does not know this worker (dropped, or restarted); registering again",
                 options_.coordinator);
    return false;
  }
  return true;
}

void RegistrationClient::Run() {
  double retry = kFirstRetrySeconds;
  while (true) {
    double interval = 0;
    if (!Register(&interval)) {
      if (!Sleep(retry)) return;
      retry = std::min(2 * retry, kMaxRetrySeconds);
      continue;
    }
    retry = kFirstRetrySeconds;
    do {
      if (!Sleep(interval)) return;
    } while (Heartbeat(interval));
  }
}

}  // namespace neuroaction::service
