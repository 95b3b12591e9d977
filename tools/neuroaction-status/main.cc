// neuroaction-status: asks a running coordinator how its run is doing.
//
//   neuroaction-status --coordinator HOST:PORT [--json] [--watch SECONDS] [--timeout SECONDS]
//                      [--tls-ca FILE [--tls-cert FILE --tls-key FILE]] [--token-file FILE]
//
// Prints a table (or, with --json, one JSON object per query on one line);
// --watch asks again every SECONDS until the run has finished or failed.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "common/service/security_flags.h"
#include "grpcpp/grpcpp.h"
#include "proto/v1/coordinator.grpc.pb.h"
#include "tools/neuroaction-status/status_report.h"

ABSL_FLAG(std::string, coordinator, "", "The coordinator's --listen address, HOST:PORT; required");
ABSL_FLAG(bool, json, false, "Print one JSON object per query (the fields of README.md, Status JSON)");
ABSL_FLAG(double, watch, 0, "Query again every SECONDS until the run has finished or failed; 0 = once");
ABSL_FLAG(double, timeout, 5, "Seconds to wait for each answer");

namespace {

constexpr char kUsage[] =
    "Shows the status of a running NeuroAction experiment.\n"
    "  neuroaction-status --coordinator HOST:PORT [--json] [--watch SECONDS] [--timeout SECONDS]\n"
    "                     [--tls-ca FILE [--tls-cert FILE --tls-key FILE]] [--token-file FILE]";

int Usage(const std::string& message) {
  std::fprintf(stderr, "neuroaction-status: %s (see --help)\n", message.c_str());
  return 2;
}

}  // namespace

static int Run(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(argc, argv, kUsage);
  if (command_line.exit_code) return *command_line.exit_code;
  if (command_line.positional.size() > 1) {
    return Usage(absl::StrCat("unexpected argument '", command_line.positional[1], "'"));
  }
  const std::string address = absl::GetFlag(FLAGS_coordinator);
  const double watch = absl::GetFlag(FLAGS_watch);
  const double timeout = absl::GetFlag(FLAGS_timeout);
  if (address.empty()) return Usage("--coordinator is required (the coordinator's --listen HOST:PORT)");
  if (!(watch >= 0)) return Usage(absl::StrCat("--watch = ", watch, ": expected seconds >= 0"));
  if (!(timeout > 0)) return Usage(absl::StrCat("--timeout = ", timeout, ": expected seconds > 0"));

  const absl::StatusOr<neuroaction::service::TransportSecurity> security =
      neuroaction::service::LoadTransportSecurityFlags();
  if (!security.ok()) return Usage(std::string(security.status().message()));
  auto stub = neuroaction::v1::Coordinator::NewStub(security->MakeChannel(address));
  for (bool first = true;; first = false) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::duration_cast<std::chrono::system_clock::duration>(
                             std::chrono::duration<double>(timeout)));
    neuroaction::v1::RunStatus status;
    const grpc::Status rpc = stub->GetStatus(&context, neuroaction::v1::StatusRequest(), &status);
    if (!rpc.ok()) {
      const char* what = rpc.error_code() == grpc::StatusCode::UNAUTHENTICATED ? "refused by the"
                         : first                                             ? "cannot reach the"
                                                                             : "lost the";
      std::fprintf(stderr, "neuroaction-status: %s coordinator at %s: %s\n", what, address.c_str(),
                   rpc.error_message().c_str());
      return 1;
    }
    if (absl::GetFlag(FLAGS_json)) {
      std::printf("%s\n", neuroaction::status::StatusJson(status).dump().c_str());
    } else {
      if (!first) std::printf("\n");
      std::printf("%s", neuroaction::status::StatusTable(status).c_str());
    }
    // A watcher whose output can no longer be written stops (main says why).
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) return 1;
    if (watch <= 0 || status.state() == "finished" || status.state() == "failed") return 0;
    std::this_thread::sleep_for(std::chrono::duration<double>(watch));
  }
}

// What was printed must have reached stdout (a full disk behind `> FILE`, a
// closed pipe): otherwise a message and a non-zero exit, never 0.
int main(int argc, char** argv) { return neuroaction::cli::FlushedExitCode("neuroaction-status", Run(argc, argv)); }
