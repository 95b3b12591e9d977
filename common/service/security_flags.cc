#include "common/service/security_flags.h"

#include <string>

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, tls_cert, "",
          "PEM certificate (chain) of this process: served on --listen with --tls-key (TLS), and presented as the "
          "client certificate when it calls other processes (mutual TLS)");
ABSL_FLAG(std::string, tls_key, "", "PEM private key of --tls-cert");
ABSL_FLAG(std::string, tls_ca, "",
          "PEM certificate(s) of the cluster's CA: calls to other processes use TLS and verify their certificate "
          "against it; a server given it accepts only clients with a certificate it signed (mutual TLS)");
ABSL_FLAG(std::string, token_file, "",
          "File holding the cluster's bearer token (surrounding whitespace ignored): sent with every call, and "
          "required on this process's own RPCs (not health or reflection)");
ABSL_FLAG(bool, insecure, false,
          "Allow serving plaintext on a non-loopback --listen address (logged as a warning); without it, that needs "
          "--tls-cert and --tls-key. Clients (no --listen) accept it and are unaffected");

namespace neuroaction::service {

TransportSecurityOptions TransportSecurityFlags() {
  return TransportSecurityOptions{.cert_file = absl::GetFlag(FLAGS_tls_cert),
                                  .key_file = absl::GetFlag(FLAGS_tls_key),
                                  .ca_file = absl::GetFlag(FLAGS_tls_ca),
                                  .token_file = absl::GetFlag(FLAGS_token_file),
                                  .insecure = absl::GetFlag(FLAGS_insecure)};
}

absl::StatusOr<TransportSecurity> LoadTransportSecurityFlags() {
  return TransportSecurity::Load(TransportSecurityFlags());
}

}  // namespace neuroaction::service
