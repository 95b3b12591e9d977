#include "common/service/transport_security.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <utility>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/io/file.h"
#include "common/service/host_port.h"
#include "grpcpp/create_channel.h"
#include "spdlog/spdlog.h"

namespace neuroaction::service {
namespace {

// PEM files and tokens are small; anything larger is the wrong file.
constexpr uint64_t kMaxSecretFileBytes = 1 << 20;

// The contents of the file `flag` names ("" when not given), or why not.
absl::StatusOr<std::string> ReadNamedFile(const char* flag, const std::string& path) {
  if (path.empty()) return std::string();
  absl::StatusOr<std::string> text =
      io::ReadFile(path, {.max_file_bytes = kMaxSecretFileBytes, .max_decompressed_bytes = kMaxSecretFileBytes});
  if (!text.ok()) return absl::InvalidArgumentError(absl::StrCat(flag, " ", path, ": ", text.status().message()));
  if (absl::StripAsciiWhitespace(*text).empty()) {
    return absl::InvalidArgumentError(absl::StrCat(flag, " ", path, ": the file is empty"));
  }
  return text;
}

// A PEM file with at least one block of `what` ("CERTIFICATE", "PRIVATE KEY").
absl::StatusOr<std::string> ReadPem(const char* flag, const std::string& path, const char* what) {
  absl::StatusOr<std::string> pem = ReadNamedFile(flag, path);
  if (!pem.ok() || pem->empty()) return pem;
  const bool found = absl::StrContains(*pem, "-----BEGIN ") &&
                     absl::StrContains(*pem, absl::StrCat(what, "-----"));
  if (!found) {
    return absl::InvalidArgumentError(
        absl::StrCat(flag, " ", path, ": no PEM ", absl::AsciiStrToLower(what), " in it (expected a '-----BEGIN ",
                     what, "-----' block)"));
  }
  return pem;
}

// The token of --token-file: its content without surrounding whitespace,
// printable ASCII (what a header value can carry).
absl::StatusOr<std::string> ReadToken(const std::string& path) {
  absl::StatusOr<std::string> text = ReadNamedFile("--token-file", path);
  if (!text.ok() || text->empty()) return text;
  std::string token(absl::StripAsciiWhitespace(*text));
  for (const char c : token) {
    if (c < 0x21 || c > 0x7e) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--token-file ", path, ": the token holds a space, control or non-ASCII character; expected one word of "
          "printable ASCII (e.g. from `openssl rand -hex 32`)"));
    }
  }
  return token;
}

}  // namespace

bool IsLoopbackHost(const std::string& host) {
  if (absl::AsciiStrToLower(host) == "localhost") return true;
  std::string literal = host;
  if (literal.size() >= 2 && literal.front() == '[' && literal.back() == ']') {
    literal = literal.substr(1, literal.size() - 2);
    in6_addr v6{};
    return ::inet_pton(AF_INET6, literal.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
  }
  in_addr v4{};
  return ::inet_pton(AF_INET, literal.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

absl::StatusOr<TransportSecurity> TransportSecurity::Load(const TransportSecurityOptions& options) {
  if (options.cert_file.empty() != options.key_file.empty()) {
    return absl::InvalidArgumentError(
        options.cert_file.empty()
            ? absl::StrCat("--tls-key ", options.key_file, " without --tls-cert: give the certificate of that key too")
            : absl::StrCat("--tls-cert ", options.cert_file,
                           " without --tls-key: give the certificate's private key too"));
  }
  TransportSecurity security;
  absl::StatusOr<std::string> cert = ReadPem("--tls-cert", options.cert_file, "CERTIFICATE");
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadPem("--tls-key", options.key_file, "PRIVATE KEY");
  if (!key.ok()) return key.status();
  absl::StatusOr<std::string> ca = ReadPem("--tls-ca", options.ca_file, "CERTIFICATE");
  if (!ca.ok()) return ca.status();
  absl::StatusOr<std::string> token = ReadToken(options.token_file);
  if (!token.ok()) return token.status();
  security.cert_pem_ = *std::move(cert);
  security.key_pem_ = *std::move(key);
  security.ca_pem_ = *std::move(ca);
  security.token_ = *std::move(token);
  security.insecure_ = options.insecure;
  return security;
}

absl::StatusOr<ServerSecurity> TransportSecurity::ForServer(const std::string& listen) const {
  std::string host;
  int port = 0;
  if (absl::Status status = SplitHostPort(listen, &host, &port); !status.ok()) return status;
  ServerSecurity server;  // plaintext until TLS is set up below
  server.tls = server_uses_tls();
  server.token = BearerTokenCheck(token_);
  if (server_uses_tls()) {
    grpc::SslServerCredentialsOptions ssl(ca_pem_.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                                          : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
    ssl.pem_root_certs = ca_pem_;
    ssl.pem_key_cert_pairs.push_back({key_pem_, cert_pem_});
    server.credentials = grpc::SslServerCredentials(ssl);
    server.description = ca_pem_.empty() ? "TLS" : "mutual TLS";
    if (!token_.empty()) server.description += ", bearer token";
    return server;
  }
  if (!ca_pem_.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--tls-ca without --tls-cert and --tls-key: --listen ", listen,
        " would serve plaintext although a CA was given; give this server's certificate and key"));
  }
  if (!IsLoopbackHost(host)) {
    if (!insecure_) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--listen ", listen,
          " is not a loopback address and would serve plaintext: give --tls-cert FILE --tls-key FILE (and --tls-ca "
          "FILE for mutual TLS), or --insecure to serve it unencrypted anyway"));
    }
    spdlog::warn("serving {} in plaintext (--insecure): anyone on the network can read and alter its traffic{}",
                 listen, token_.empty() ? ", and call it without credentials (no --token-file)" : "");
  }
  if (!token_.empty()) server.description += ", bearer token";
  return server;
}

std::shared_ptr<grpc::Channel> TransportSecurity::MakeChannel(const std::string& target,
                                                              const grpc::ChannelArguments& arguments) const {
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (client_uses_tls()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ca_pem_;  // "" = the system's roots
    ssl.pem_private_key = key_pem_;
    ssl.pem_cert_chain = cert_pem_;
    credentials = grpc::SslCredentials(ssl);
  }
  std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>> interceptors;
  if (!token_.empty()) interceptors.push_back(BearerTokenInterceptor(token_));
  return grpc::experimental::CreateCustomChannelWithInterceptors(target, credentials, arguments,
                                                                 std::move(interceptors));
}

}  // namespace neuroaction::service
