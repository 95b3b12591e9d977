// Certificates for the security tests, made with the openssl command-line
// tool at test time (the commands of README.md, Securing a cluster): the
// cluster's CA and a second, unrelated CA; a node certificate (server and
// client, SAN IP:127.0.0.1 and DNS:localhost) and an operator's client
// certificate signed by the cluster's CA; a node certificate signed by the
// other CA; and two bearer tokens. EC P-256 keys: fractions of a second.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace neuroaction::testing {

class TestCertificates {
 public:
  // Makes everything in `dir`; ok() says whether it worked (false where
  // openssl is missing), error() what failed.
  explicit TestCertificates(const std::filesystem::path& dir) : dir_(dir) {
    if (std::system("command -v openssl >/dev/null 2>&1") != 0) {
      error_ = "the openssl command is not installed (deploy/install-deps.sh installs it)";
      return;
    }
    const std::string d = dir.string();
    const std::string log = " >>" + d + "/openssl.log 2>&1";
    const auto ca = [&](const std::string& name) {
      return "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 -subj /CN=" + name +
             " -keyout " + d + "/" + name + ".key -out " + d + "/" + name + ".pem" + log;
    };
    const auto signed_by = [&](const std::string& name, const std::string& issuer, const std::string& extensions) {
      return "openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj /CN=" + name + " -keyout " +
             d + "/" + name + ".key -out " + d + "/" + name + ".csr" + log + " && printf '" + extensions + "' >" + d +
             "/" + name + ".ext && openssl x509 -req -days 2 -in " + d + "/" + name + ".csr -CA " + d + "/" + issuer +
             ".pem -CAkey " + d + "/" + issuer + ".key -CAcreateserial -extfile " + d + "/" + name + ".ext -out " +
             d + "/" + name + ".pem" + log;
    };
    const std::string node = "subjectAltName=IP:127.0.0.1,DNS:localhost\\nextendedKeyUsage=serverAuth,clientAuth\\n";
    const std::string client = "extendedKeyUsage=clientAuth\\n";
    const std::string steps[] = {
        ca("ca"),
        ca("other-ca"),
        signed_by("node", "ca", node),
        signed_by("operator", "ca", client),
        signed_by("rogue", "other-ca", node),
        "openssl rand -hex 32 >" + d + "/token && openssl rand -hex 32 >" + d + "/wrong-token",
    };
    for (const std::string& step : steps) {
      if (std::system(step.c_str()) != 0) {
        error_ = "openssl failed: " + step;
        return;
      }
    }
    ok_ = true;
  }

  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }

  // dir/NAME (ca.pem, node.pem, node.key, operator.pem, rogue.pem, token, ...).
  std::string File(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
  bool ok_ = false;
  std::string error_;
};

}  // namespace neuroaction::testing
