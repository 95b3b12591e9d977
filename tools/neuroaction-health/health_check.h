// One call of a gRPC server's standard health service
// (grpc.health.v1.Health/Check), the question grpc_health_probe and
// Kubernetes' gRPC probes ask; for container health checks and scripts that
// wait for a worker or coordinator to serve.
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "common/service/transport_security.h"

namespace neuroaction::health {

// grpc.health.v1.HealthCheckResponse.ServingStatus, same numbers.
enum class ServingStatus { kUnknown = 0, kServing = 1, kNotServing = 2, kServiceUnknown = 3 };

// "SERVING", "NOT_SERVING", ... as the protocol names them.
absl::string_view ServingStatusName(ServingStatus status);

// The server's answer for `service` ("" = the server as a whole), or why there
// is none: UNAVAILABLE when nothing answers at `address`, DEADLINE_EXCEEDED
// after `timeout`, NOT_FOUND for a service the server does not know,
// UNIMPLEMENTED when it serves no health service. The channel is secured
// as `security` says (default: plaintext).
absl::StatusOr<ServingStatus> CheckHealth(const std::string& address, const std::string& service,
                                          absl::Duration timeout,
                                          const service::TransportSecurity& security = service::TransportSecurity());

}  // namespace neuroaction::health
