// neuroaction-health: asks a worker or coordinator (any gRPC server with the
// standard health service) whether it serves; for container health checks
// and scripts. Prints the serving status; exits 0 for SERVING, 1 otherwise
// (including no answer, with the reason on stderr), 2 on bad usage.
//
//   neuroaction-health [--service NAME] [--timeout 2s] [--tls-ca FILE [--tls-cert FILE --tls-key FILE]] HOST:PORT
//
// The health service needs no token (probes carry none); a server with
// mutual TLS wants the client certificate all the same.
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "absl/time/time.h"
#include "common/cli/command_line.h"
#include "common/service/security_flags.h"
#include "tools/neuroaction-health/health_check.h"

ABSL_FLAG(std::string, service, "", "Service to ask about; empty = the server as a whole");
ABSL_FLAG(absl::Duration, timeout, absl::Seconds(2), "How long to wait for the answer (e.g. 500ms, 2s)");

namespace {

constexpr char kUsage[] =
    "Asks a gRPC server's standard health service whether it serves.\n"
    "  neuroaction-health [--service NAME] [--timeout 2s] [--tls-ca FILE [--tls-cert FILE --tls-key FILE]] HOST:PORT\n"
    "Prints SERVING, NOT_SERVING, SERVICE_UNKNOWN or UNKNOWN; exit 0 only for SERVING.";

}  // namespace

static int Run(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(argc, argv, kUsage);
  if (command_line.exit_code) return *command_line.exit_code;
  if (command_line.positional.size() != 2) {
    std::fprintf(stderr, "neuroaction-health: expected one HOST:PORT, got %zu arguments (see --help)\n",
                 command_line.positional.size() - 1);
    return 2;
  }
  const absl::Duration timeout = absl::GetFlag(FLAGS_timeout);
  if (timeout <= absl::ZeroDuration()) {
    std::fprintf(stderr, "neuroaction-health: --timeout = %s: expected a positive duration\n",
                 absl::FormatDuration(timeout).c_str());
    return 2;
  }
  const absl::StatusOr<neuroaction::service::TransportSecurity> security =
      neuroaction::service::LoadTransportSecurityFlags();
  if (!security.ok()) {
    std::fprintf(stderr, "neuroaction-health: %s\n", std::string(security.status().message()).c_str());
    return 2;
  }
  const absl::StatusOr<neuroaction::health::ServingStatus> status =
      neuroaction::health::CheckHealth(command_line.positional[1], absl::GetFlag(FLAGS_service), timeout, *security);
  if (!status.ok()) {
    std::fprintf(stderr, "neuroaction-health: %s\n", status.status().ToString().c_str());
    return 1;
  }
  std::printf("%s\n", std::string(neuroaction::health::ServingStatusName(*status)).c_str());
  return *status == neuroaction::health::ServingStatus::kServing ? 0 : 1;
}

// What was printed must have reached stdout (a full disk behind `> FILE`, a
// closed pipe): otherwise a message and a non-zero exit, never 0.
int main(int argc, char** argv) { return neuroaction::cli::FlushedExitCode("neuroaction-health", Run(argc, argv)); }
