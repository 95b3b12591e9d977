#include "coordinator/worker_client.h"

#include <chrono>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/service/call_handoff.h"
#include "common/service/status_conversion.h"
#include "common/wire/request_validation.h"
#include "grpcpp/grpcpp.h"

namespace neuroaction::coordinator {
namespace {

std::chrono::system_clock::time_point Deadline(double timeout_seconds) {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(timeout_seconds));
}

std::shared_ptr<grpc::Channel> MakeChannel(const std::string& address, const service::TransportSecurity& security) {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(wire::kMaxMessageBytes);
  arguments.SetMaxSendMessageSize(wire::kMaxMessageBytes);
  // A worker that restarts or comes up late is found again within a second
  // or two (gRPC's default backoff grows to two minutes).
  arguments.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 200);
  arguments.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, 200);
  arguments.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 2000);
  // Each worker address gets its own connection, even when two workers'
  // channels would otherwise share one subchannel.
  arguments.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return security.MakeChannel(address, arguments);
}

}  // namespace

EvaluateRpc::EvaluateRpc() : context_(std::make_unique<grpc::ClientContext>()) {}
EvaluateRpc::~EvaluateRpc() = default;

void EvaluateRpc::Cancel() { context_->TryCancel(); }

WorkerClient::WorkerClient(const std::string& address, const service::TransportSecurity& security)
    : address_(address), channel_(MakeChannel(address, security)), stub_(v1::Worker::NewStub(channel_)) {}

WorkerClient::~WorkerClient() = default;

void WorkerClient::Evaluate(EvaluateRpc& rpc, double timeout_seconds, std::function<void(absl::Status)> done) {
  rpc.context_->set_deadline(Deadline(timeout_seconds));
  service::CallStarting(&rpc);
  stub_->async()->Evaluate(rpc.context_.get(), &rpc.request, &rpc.response,
                           [&rpc, done = std::move(done)](grpc::Status status) {
                             service::CallbackRunning(&rpc);
                             done(service::FromGrpcStatus(status));
                           });
}

void WorkerClient::GetInfo(double timeout_seconds, std::function<void(absl::StatusOr<v1::WorkerInfo>)> done) {
  struct Probe {
    grpc::ClientContext context;
    v1::WorkerInfoRequest request;
    v1::WorkerInfo response;
  };
  auto probe = std::make_shared<Probe>();
  Probe* call = probe.get();
  call->context.set_deadline(Deadline(timeout_seconds));
  service::CallStarting(call);
  stub_->async()->GetInfo(&call->context, &call->request, &call->response,
                          [probe = std::move(probe), done = std::move(done)](grpc::Status status) mutable {
                            service::CallbackRunning(probe.get());
                            absl::StatusOr<v1::WorkerInfo> info = probe->response;
                            if (!status.ok()) info = service::FromGrpcStatus(status);
                            // The context holds a reference to the channel; it goes
                            // first, so that `done` may let the channel's owner
                            // destroy it (on another thread).
                            probe.reset();
                            done(std::move(info));
                          });
}

}  // namespace neuroaction::coordinator
