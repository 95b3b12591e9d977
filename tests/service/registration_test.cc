// neuroaction-worker --coordinator ADDR against a coordinator double served
// by the test: the worker registers (protocol version, its address, its
// threads), heartbeats at the interval it was given, registers again when the
// coordinator no longer knows it, and again when a coordinator comes back on
// the address after being away.
#include <signal.h>

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "grpcpp/security/server_credentials.h"
#include "grpcpp/server.h"
#include "grpcpp/server_builder.h"
#include "gtest/gtest.h"
#include "proto/v1/coordinator.grpc.pb.h"
#include "proto/v1/evaluation.pb.h"
#include "tests/service/worker_process.h"
#include "tests/support/binary_test.h"

namespace neuroaction::testing {
namespace {

// Records what workers send; answers as a coordinator would, forgetting
// every worker when told to (as after a restart).
class CoordinatorDouble final : public v1::Coordinator::Service {
 public:
  grpc::Status RegisterWorker(grpc::ServerContext*, const v1::RegisterWorkerRequest* request,
                              v1::RegisterWorkerResponse* response) override {
    std::lock_guard<std::mutex> lock(mutex_);
    registrations_.push_back(*request);
    known_ = true;
    response->set_run_id("run-under-test");
    response->set_heartbeat_interval_seconds(0.1);
    return grpc::Status::OK;
  }
  grpc::Status Heartbeat(grpc::ServerContext*, const v1::HeartbeatRequest* request,
                         v1::HeartbeatResponse* response) override {
    std::lock_guard<std::mutex> lock(mutex_);
    heartbeats_.push_back(*request);
    response->set_registered(known_);
    return grpc::Status::OK;
  }

  void Forget() {
    std::lock_guard<std::mutex> lock(mutex_);
    known_ = false;
  }
  std::vector<v1::RegisterWorkerRequest> registrations() {
    std::lock_guard<std::mutex> lock(mutex_);
    return registrations_;
  }
  std::vector<v1::HeartbeatRequest> heartbeats() {
    std::lock_guard<std::mutex> lock(mutex_);
    return heartbeats_;
  }

 private:
  std::mutex mutex_;
  bool known_ = false;
  std::vector<v1::RegisterWorkerRequest> registrations_;
  std::vector<v1::HeartbeatRequest> heartbeats_;
};

std::unique_ptr<grpc::Server> Serve(CoordinatorDouble& coordinator, const std::string& address, int* port) {
  grpc::ServerBuilder builder;
  builder.AddListeningPort(address, grpc::InsecureServerCredentials(), port);
  builder.RegisterService(&coordinator);
  return builder.BuildAndStart();
}

// Polls `condition` every 10 ms for up to `limit`.
bool Eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

using RegistrationTest = BinaryTest;

TEST_F(RegistrationTest, WorkerRegistersHeartbeatsAndRegistersAgainWhenForgottenOrAfterAnOutage) {
  CoordinatorDouble first;
  int port = 0;
  std::unique_ptr<grpc::Server> server = Serve(first, "127.0.0.1:0", &port);
  ASSERT_NE(port, 0);
  const std::string coordinator = "127.0.0.1:" + std::to_string(port);

  WorkerProcess worker;
  const std::string address = worker.Start(Path("worker.log"), {"--threads", "2", "--coordinator", coordinator});
  ASSERT_FALSE(address.empty()) << worker.Stderr();

  ASSERT_TRUE(Eventually([&] { return first.registrations().size() == 1; }, std::chrono::seconds(10)))
      << worker.Stderr();
  const v1::RegisterWorkerRequest registration = first.registrations()[0];
  EXPECT_EQ(registration.protocol_version(), static_cast<uint32_t>(v1::PROTOCOL_VERSION));
  EXPECT_EQ(registration.address(), address);
  EXPECT_EQ(registration.threads(), 2);
  EXPECT_NE(registration.worker_id(), "");
  EXPECT_TRUE(Eventually([&] { return first.heartbeats().size() >= 3; }, std::chrono::seconds(10)));
  EXPECT_EQ(first.heartbeats()[0].worker_id(), registration.worker_id());
  EXPECT_EQ(first.heartbeats()[0].address(), address);
  EXPECT_NE(worker.Stderr().find("registered with coordinator " + coordinator + " (run run-under-test)"),
            std::string::npos)
      << worker.Stderr();

  first.Forget();
  EXPECT_TRUE(Eventually([&] { return first.registrations().size() == 2; }, std::chrono::seconds(10)))
      << worker.Stderr();
  EXPECT_NE(worker.Stderr().find("does not know this worker"), std::string::npos) << worker.Stderr();

  // The coordinator goes away; a new one comes up on the same address.
  server->Shutdown(std::chrono::system_clock::now());
  server->Wait();
  server.reset();
  EXPECT_TRUE(worker.WaitForStderr("heartbeat to coordinator " + coordinator + " failed", std::chrono::seconds(10)))
      << worker.Stderr();
  CoordinatorDouble second;
  int same_port = 0;
  server = Serve(second, coordinator, &same_port);
  ASSERT_EQ(same_port, port);
  ASSERT_TRUE(Eventually([&] { return second.registrations().size() == 1; }, std::chrono::seconds(20)))
      << worker.Stderr();
  EXPECT_EQ(second.registrations()[0].worker_id(), registration.worker_id());

  worker.Signal(SIGTERM);
  EXPECT_EQ(worker.WaitForExit(std::chrono::seconds(10)), std::optional<int>(0)) << worker.Stderr();
  server->Shutdown(std::chrono::system_clock::now());
}

}  // namespace
}  // namespace neuroaction::testing
