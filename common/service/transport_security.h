// How every NeuroAction process secures its gRPC channels (README.md,
// Securing a cluster): TLS from PEM files, mutual TLS when a server is given
// the cluster's CA, and a bearer token on control and status calls. The one
// place that makes server credentials and client channels; the coordinator,
// the worker, neuroaction-status and neuroaction-health all go through it
// (their flags: common/service/security_flags.h).
//
//   server (--listen)  TLS when it has --tls-cert and --tls-key; with
//                      --tls-ca too it requires and verifies a client
//                      certificate signed by that CA (mutual TLS). Without
//                      TLS it serves plaintext only on a loopback address
//                      (127.0.0.0/8, ::1, localhost) unless --insecure, which
//                      is logged as a warning.
//   client (channels)  TLS when it has --tls-ca (the CA that signed the
//                      server's certificate) or --tls-cert (no --tls-ca: the
//                      system's roots); it presents --tls-cert/--tls-key as
//                      its client certificate. Plaintext otherwise.
//   token              with --token-file, servers require
//                      "authorization: Bearer TOKEN" on their own services
//                      (bearer_token.h) and clients send it on every call.
#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/service/bearer_token.h"
#include "grpcpp/channel.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/support/channel_arguments.h"

namespace neuroaction::service {

// The files as the user named them (--tls-cert, --tls-key, --tls-ca,
// --token-file) and --insecure; "" = not given.
struct TransportSecurityOptions {
  std::string cert_file = "";
  std::string key_file = "";
  std::string ca_file = "";
  std::string token_file = "";
  bool insecure = false;
};

// What a server needs: its credentials and the token check of its services
// (default: plaintext, no token).
struct ServerSecurity {
  std::shared_ptr<grpc::ServerCredentials> credentials = grpc::InsecureServerCredentials();
  bool tls = false;
  BearerTokenCheck token;
  // For the log: "plaintext", "TLS", "mutual TLS", each with ", bearer token".
  std::string description = "plaintext";
};

class TransportSecurity {
 public:
  // Plaintext, no token (loopback only for servers).
  TransportSecurity() = default;

  // Reads the files `options` names. InvalidArgument naming the flag and
  // the file for an unreadable or empty file, one that holds no PEM
  // certificate (or key), a token with characters a header cannot carry,
  // or --tls-cert without --tls-key (and the reverse).
  static absl::StatusOr<TransportSecurity> Load(const TransportSecurityOptions& options);

  // The credentials to serve `listen` (HOST:PORT) with. InvalidArgument
  // naming `listen` and the flags to pass for plaintext on a non-loopback
  // address without --insecure, and for --tls-ca without a certificate of
  // its own (the server would be plaintext although a CA was given).
  absl::StatusOr<ServerSecurity> ForServer(const std::string& listen) const;

  // A channel to `target` (any gRPC target) with this process's client
  // credentials and, with a token, the token on every call.
  std::shared_ptr<grpc::Channel> MakeChannel(const std::string& target,
                                             const grpc::ChannelArguments& arguments = grpc::ChannelArguments()) const;

  bool client_uses_tls() const { return !ca_pem_.empty() || !cert_pem_.empty(); }
  bool server_uses_tls() const { return !cert_pem_.empty(); }
  bool has_token() const { return !token_.empty(); }

 private:
  std::string cert_pem_;
  std::string key_pem_;
  std::string ca_pem_;
  std::string token_;
  bool insecure_ = false;
};

// Whether `host` (as SplitHostPort gives it: IPv6 in brackets) names this
// machine's loopback interface only: 127.0.0.0/8, [::1] or localhost.
bool IsLoopbackHost(const std::string& host);

}  // namespace neuroaction::service
