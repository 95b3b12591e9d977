// TransportSecurity's refusals, word for word (they are what a user sees at
// start-up), which hosts count as loopback, and the token comparison.
#include "common/service/transport_security.h"

#include <string>

#include "gtest/gtest.h"
#include "tests/support/binary_test.h"
#include "tests/support/test_certificates.h"

namespace {

using neuroaction::service::ConstantTimeEquals;
using neuroaction::service::IsLoopbackHost;
using neuroaction::service::TransportSecurity;
using neuroaction::service::TransportSecurityOptions;

class TransportSecurityTest : public neuroaction::testing::BinaryTest {
 protected:
  std::string LoadError(const TransportSecurityOptions& options) const {
    absl::StatusOr<TransportSecurity> security = TransportSecurity::Load(options);
    EXPECT_FALSE(security.ok());
    EXPECT_EQ(security.status().code(), absl::StatusCode::kInvalidArgument);
    return std::string(security.status().message());
  }
  std::string ServerError(const TransportSecurity& security, const std::string& listen) const {
    absl::StatusOr<neuroaction::service::ServerSecurity> server = security.ForServer(listen);
    EXPECT_FALSE(server.ok());
    EXPECT_EQ(server.status().code(), absl::StatusCode::kInvalidArgument);
    return std::string(server.status().message());
  }
};

TEST_F(TransportSecurityTest, BadFilesAreNamedWithTheirFlag) {
  const std::string pem = Write("cert.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  const std::string key = Write("key.pem", "-----BEGIN PRIVATE KEY-----\nMIIB\n-----END PRIVATE KEY-----\n");
  EXPECT_EQ(LoadError({.cert_file = pem}),
            "--tls-cert " + pem + " without --tls-key: give the certificate's private key too");
  EXPECT_EQ(LoadError({.key_file = key}), "--tls-key " + key + " without --tls-cert: give the certificate of that key too");
  EXPECT_EQ(LoadError({.cert_file = key, .key_file = key}),
            "--tls-cert " + key + ": no PEM certificate in it (expected a '-----BEGIN CERTIFICATE-----' block)");
  EXPECT_EQ(LoadError({.cert_file = pem, .key_file = pem}),
            "--tls-key " + pem + ": no PEM private key in it (expected a '-----BEGIN PRIVATE KEY-----' block)");
  const std::string missing = Path("missing.pem");
  EXPECT_EQ(LoadError({.ca_file = missing}), "--tls-ca " + missing + ": cannot open '" + missing +
                                                 "': No such file or directory");
  EXPECT_EQ(LoadError({.token_file = Write("empty", " \n")}), "--token-file " + Path("empty") + ": the file is empty");
  EXPECT_EQ(LoadError({.token_file = Write("two-words", "two words\n")}),
            "--token-file " + Path("two-words") +
                ": the token holds a space, control or non-ASCII character; expected one word of printable ASCII "
                "(e.g. from `openssl rand -hex 32`)");
  EXPECT_TRUE(TransportSecurity::Load({.cert_file = pem, .key_file = key, .ca_file = pem,
                                       .token_file = Write("token", "  s3cret\n")})
                  .ok());
}

TEST_F(TransportSecurityTest, PlaintextOffLoopbackNeedsInsecure) {
  const TransportSecurity plaintext;
  for (const std::string listen : {"127.0.0.1:0", "127.3.4.5:7000", "[::1]:0", "localhost:50051"}) {
    absl::StatusOr<neuroaction::service::ServerSecurity> server = plaintext.ForServer(listen);
    ASSERT_TRUE(server.ok()) << listen << ": " << server.status();
    EXPECT_FALSE(server->tls);
    EXPECT_EQ(server->description, "plaintext");
  }
  EXPECT_EQ(ServerError(plaintext, "10.0.0.7:50051"),
            "--listen 10.0.0.7:50051 is not a loopback address and would serve plaintext: give --tls-cert FILE "
            "--tls-key FILE (and --tls-ca FILE for mutual TLS), or --insecure to serve it unencrypted anyway");
  const TransportSecurity insecure = TransportSecurity::Load({.insecure = true}).value();
  EXPECT_TRUE(insecure.ForServer("0.0.0.0:50051").ok());
  EXPECT_EQ(ServerError(plaintext, "0.0.0.0"), "address '0.0.0.0': no port, expected HOST:PORT");

  const std::string ca = Write("ca.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  EXPECT_EQ(ServerError(TransportSecurity::Load({.ca_file = ca}).value(), "127.0.0.1:0"),
            "--tls-ca without --tls-cert and --tls-key: --listen 127.0.0.1:0 would serve plaintext although a CA was "
            "given; give this server's certificate and key");
}

TEST_F(TransportSecurityTest, TlsServersAndClientsFromRealCertificates) {
  const neuroaction::testing::TestCertificates certificates(dir_);
  if (!certificates.ok()) GTEST_SKIP() << "no test certificates: " << certificates.error();
  const TransportSecurity mutual = TransportSecurity::Load({.cert_file = certificates.File("node.pem"),
                                                            .key_file = certificates.File("node.key"),
                                                            .ca_file = certificates.File("ca.pem"),
                                                            .token_file = certificates.File("token")})
                                       .value();
  absl::StatusOr<neuroaction::service::ServerSecurity> server = mutual.ForServer("0.0.0.0:0");
  ASSERT_TRUE(server.ok()) << server.status();
  EXPECT_TRUE(server->tls);
  EXPECT_TRUE(server->token.required());
  EXPECT_EQ(server->description, "mutual TLS, bearer token");
  EXPECT_TRUE(mutual.client_uses_tls());
}

TEST(LoopbackTest, OnlyTheLoopbackInterfaceCounts) {
  for (const std::string host : {"127.0.0.1", "127.255.0.9", "[::1]", "localhost", "LOCALHOST"}) {
    EXPECT_TRUE(IsLoopbackHost(host)) << host;
  }
  for (const std::string host : {"0.0.0.0", "[::]", "10.0.0.1", "128.0.0.1", "[::2]", "localhost.example.org",
                                 "worker", "127.0.0.1.example", "::1"}) {
    EXPECT_FALSE(IsLoopbackHost(host)) << host;
  }
}

TEST(ConstantTimeEqualsTest, EqualOnlyForTheSameBytes) {
  EXPECT_TRUE(ConstantTimeEquals("", ""));
  EXPECT_TRUE(ConstantTimeEquals("s3cret", "s3cret"));
  EXPECT_FALSE(ConstantTimeEquals("s3cret", "s3creT"));
  EXPECT_FALSE(ConstantTimeEquals("s3cret", "s3cre"));
  EXPECT_FALSE(ConstantTimeEquals("s3cre", "s3cret"));
  EXPECT_FALSE(ConstantTimeEquals("", "x"));
  EXPECT_FALSE(ConstantTimeEquals(std::string("a\0b", 3), std::string("a\0c", 3)));
}

}  // namespace
