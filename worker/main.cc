// neuroaction-worker: serves neuroaction.v1.Worker (evaluation of candidate
// policies on episode seeds) plus the standard health and reflection
// services, until SIGTERM or SIGINT; then it stops taking batches, finishes
// the ones in flight (up to --grace seconds) and exits 0.
//
//   neuroaction-worker --listen HOST:PORT [--threads T] [--coordinator ADDR]
//                      [--advertise HOST:PORT] [--grace SECONDS]
//                      [--tls-cert FILE --tls-key FILE [--tls-ca FILE]] [--token-file FILE] [--insecure]
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_line.h"
#include "common/service/grpc_server.h"
#include "common/service/registration_client.h"
#include "common/service/security_flags.h"
#include "common/service/worker_service.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, listen, "", "HOST:PORT to serve on (port 0: any free port, logged); required");
ABSL_FLAG(int, threads, 0, "Evaluation threads; 0 = one per hardware thread");
ABSL_FLAG(std::string, coordinator, "",
          "HOST:PORT of a coordinator to register with and heartbeat (joins its running experiment)");
ABSL_FLAG(std::string, advertise, "",
          "HOST:PORT the coordinator should use to reach this worker; default: the listen address, with this "
          "machine's host name when listening on all interfaces");
ABSL_FLAG(double, grace, 25, "Seconds in-flight batches get to finish after SIGTERM/SIGINT");

namespace {

int Usage(const std::string& message) {
  std::fprintf(stderr, "neuroaction-worker: %s (see --help)\n", message.c_str());
  return 2;
}

// The address to register: --advertise, else the bound address with a
// wildcard host replaced by the host name.
std::string AdvertisedAddress(const std::string& bound) {
  if (std::string advertise = absl::GetFlag(FLAGS_advertise); !advertise.empty()) return advertise;
  std::string host;
  int port = 0;
  if (!neuroaction::service::SplitHostPort(bound, &host, &port).ok()) return bound;
  if (host == "0.0.0.0" || host == "[::]" || host == "[::0]") {
    char name[256] = {};
    if (::gethostname(name, sizeof(name) - 1) == 0 && name[0] != '\0') return absl::StrCat(name, ":", port);
  }
  return bound;
}

int Run(const sigset_t& stop_signals) {
  namespace service = neuroaction::service;
  const std::string listen = absl::GetFlag(FLAGS_listen);
  if (listen.empty()) return Usage("--listen HOST:PORT is required");
  if (absl::Status s = [&] {
        std::string host;
        int port = 0;
        return service::SplitHostPort(listen, &host, &port);
      }();
      !s.ok()) {
    return Usage(absl::StrCat("--listen: ", s.message()));
  }
  int threads = absl::GetFlag(FLAGS_threads);
  if (threads < 0 || threads > 1024) return Usage(absl::StrCat("--threads = ", threads, ": expected 0..1024"));
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double grace = absl::GetFlag(FLAGS_grace);
  if (!(grace >= 0)) return Usage(absl::StrCat("--grace = ", grace, ": expected a number of seconds >= 0"));
  if (std::string advertise = absl::GetFlag(FLAGS_advertise); !advertise.empty()) {
    std::string host;
    int port = 0;
    if (absl::Status s = service::SplitHostPort(advertise, &host, &port); !s.ok() || port == 0) {
      return Usage(absl::StrCat("--advertise: ", s.ok() ? "port 0 cannot be reached" : std::string(s.message())));
    }
  }

  absl::StatusOr<service::TransportSecurity> security = service::LoadTransportSecurityFlags();
  if (!security.ok()) return Usage(std::string(security.status().message()));
  absl::StatusOr<service::ServerSecurity> server_security = security->ForServer(listen);
  if (!server_security.ok()) return Usage(std::string(server_security.status().message()));

  service::WorkerOptions options;
  options.threads = threads;
  options.worker_id = service::DefaultWorkerId();
  options.token = server_security->token;
  service::WorkerService worker(options);
  absl::StatusOr<service::RunningServer> server = service::StartServer(listen, {&worker}, *server_security);
  if (!server.ok()) {
    spdlog::error("{}", std::string(server.status().message()));
    return 1;
  }
  spdlog::info("listening on {}", server->address);
  spdlog::info("worker {} evaluating on {} threads; calls: {}", options.worker_id, threads,
               server_security->description);

  std::unique_ptr<service::RegistrationClient> registration;
  if (std::string coordinator = absl::GetFlag(FLAGS_coordinator); !coordinator.empty()) {
    service::RegistrationOptions join;
    join.coordinator = coordinator;
    join.address = AdvertisedAddress(server->address);
    join.threads = threads;
    join.worker_id = options.worker_id;
    join.security = *security;
    registration = std::make_unique<service::RegistrationClient>(join);
  }

  int signal = 0;
  sigwait(&stop_signals, &signal);
  spdlog::info("{}: finishing in-flight batches (up to {} s), taking no new ones", strsignal(signal), grace);
  if (registration) registration->Stop();
  server->server->Shutdown(std::chrono::system_clock::now() +
                           std::chrono::duration_cast<std::chrono::system_clock::duration>(
                               std::chrono::duration<double>(grace)));
  server->server->Wait();
  spdlog::info("stopped");
  return 0;
}

}  // namespace

constexpr char kUsage[] =
    "Serves the NeuroAction evaluation service (neuroaction.v1.Worker) until SIGTERM/SIGINT.\n"
    "  neuroaction-worker --listen HOST:PORT [--threads T] [--coordinator ADDR]\n"
    "                     [--advertise HOST:PORT] [--grace SECONDS]\n"
    "                     [--tls-cert FILE --tls-key FILE [--tls-ca FILE]] [--token-file FILE] [--insecure]\n"
    "Serving plaintext on a non-loopback --listen address needs --insecure (README.md, Securing a cluster).";

int main(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(argc, argv, kUsage);
  if (command_line.exit_code) return *command_line.exit_code;
  if (command_line.positional.size() > 1) {
    return Usage(absl::StrCat("unexpected argument '", command_line.positional[1], "'"));
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("worker"));
  spdlog::set_pattern("[%H:%M:%S.%e] %v");
  // Blocked before any thread starts, so every gRPC and evaluation thread
  // inherits the mask and only sigwait() in Run sees them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  return Run(stop_signals);
}
