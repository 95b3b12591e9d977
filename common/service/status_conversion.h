// absl::Status <-> grpc::Status. Both use the canonical gRPC code numbers,
// so the code and the message cross unchanged.
#pragma once

#include "absl/status/status.h"
#include "grpcpp/support/status.h"

namespace neuroaction::service {

grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace neuroaction::service
