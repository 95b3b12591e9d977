// neuroaction-health against a real gRPC server with the standard health
// service (gRPC's own implementation, as the worker and coordinator serve it).
#include <memory>
#include <string>

#include "grpcpp/generic/async_generic_service.h"
#include "grpcpp/grpcpp.h"
#include "grpcpp/health_check_service_interface.h"
#include "gtest/gtest.h"
#include "tests/deploy/deploy_support.h"
#include "tests/support/binary_test.h"

namespace {

using neuroaction::testing::CommandResult;

class HealthCheckTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    grpc::EnableDefaultHealthCheckService(true);
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    // A server needs one service of its own to start; this one answers UNIMPLEMENTED.
    builder.RegisterCallbackGenericService(&no_methods_);
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    ASSERT_GT(port_, 0);
  }
  void TearDown() override {
    if (server_) server_->Shutdown();
    BinaryTest::TearDown();
  }

  std::string Address() const { return "127.0.0.1:" + std::to_string(port_); }
  CommandResult Health(const std::string& arguments) const { return RunBinary("neuroaction-health", arguments); }

  int port_ = 0;
  grpc::CallbackGenericService no_methods_;
  std::unique_ptr<grpc::Server> server_;
};

TEST_F(HealthCheckTest, AServingServerAnswersServing) {
  const CommandResult result = Health(Address());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "SERVING\n");
}

// A probe's answer that cannot be written (a full disk, here /dev/full) is
// not a pass.
TEST_F(HealthCheckTest, AnAnswerThatCannotBeWrittenIsAFailure) {
  const CommandResult result = Health(Address() + " > /dev/full");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "neuroaction-health: cannot write standard output: No space left on device\n");
}

TEST_F(HealthCheckTest, ANotServingServerFailsTheCheck) {
  server_->GetHealthCheckService()->SetServingStatus(false);
  const CommandResult result = Health(Address());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.out, "NOT_SERVING\n");
}

TEST_F(HealthCheckTest, ANamedServiceIsAskedAbout) {
  server_->GetHealthCheckService()->SetServingStatus("neuroaction.v1.Worker", true);
  const CommandResult known = Health("--service neuroaction.v1.Worker " + Address());
  EXPECT_EQ(known.exit_code, 0) << known.err;
  EXPECT_EQ(known.out, "SERVING\n");
  const CommandResult unknown = Health("--service no.such.Service " + Address());
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_EQ(unknown.out, "");
  EXPECT_EQ(unknown.err, "neuroaction-health: NOT_FOUND: " + Address() + ": service name unknown\n");
}

TEST_F(HealthCheckTest, NothingListeningIsUnavailable) {
  const int port = neuroaction::testing::FreePortRange(1);
  const CommandResult result = Health("--timeout 1s 127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err.rfind("neuroaction-health: UNAVAILABLE: 127.0.0.1:" + std::to_string(port) + ": ", 0), 0u)
      << result.err;
}

TEST_F(HealthCheckTest, BadUsageExitsTwo) {
  EXPECT_EQ(Health("").err, "neuroaction-health: expected one HOST:PORT, got 0 arguments (see --help)\n");
  EXPECT_EQ(Health("").exit_code, 2);
  const CommandResult timeout = Health("--timeout 0s " + Address());
  EXPECT_EQ(timeout.exit_code, 2);
  EXPECT_EQ(timeout.err, "neuroaction-health: --timeout = 0: expected a positive duration\n");
  const CommandResult help = Health("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--service=\"\""), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--timeout=2s"), std::string::npos) << help.out;
}

}  // namespace
