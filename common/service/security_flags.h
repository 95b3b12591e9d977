// The security flags every NeuroAction process that speaks gRPC takes
// (neuroaction-coordinator, neuroaction-worker, neuroaction-status,
// neuroaction-health), defined once: --tls-cert, --tls-key, --tls-ca,
// --token-file, --insecure (their meaning: transport_security.h).
#pragma once

#include "absl/status/statusor.h"
#include "common/service/transport_security.h"

namespace neuroaction::service {

// The flags as given.
TransportSecurityOptions TransportSecurityFlags();

// TransportSecurity::Load of the flags.
absl::StatusOr<TransportSecurity> LoadTransportSecurityFlags();

}  // namespace neuroaction::service
