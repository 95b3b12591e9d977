#include "coordinator/evaluation_flags.h"

#include <algorithm>
#include <string>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(int, local_workers, 0, "Evaluation threads in this process; 0 = one per hardware thread");
ABSL_FLAG(std::string, workers, "",
          "Evaluate on neuroaction-worker processes instead: HOST:PORT,HOST:PORT,... and/or dns:///NAME:PORT (every "
          "address of NAME, re-resolved every --dns-refresh s), or 'registered' (only workers started with "
          "--coordinator, which needs --listen)");
ABSL_FLAG(double, worker_timeout, 60,
          "Seconds a run waits while no worker is ready before it fails (the checkpoint stays for --resume)");
ABSL_FLAG(double, batch_timeout, 30,
          "Deadline in seconds of one batch sent to a worker; a worker that misses it is marked failed and its "
          "batch goes to others");
ABSL_FLAG(double, dns_refresh, 5, "Seconds between two resolutions of a dns:/// worker name");

namespace neuroaction::coordinator {

absl::StatusOr<EvaluationChoice> EvaluationChoiceFromFlags(const service::TransportSecurity& security, bool listen) {
  EvaluationChoice choice;
  const int local_workers = absl::GetFlag(FLAGS_local_workers);
  if (local_workers < 0 || local_workers > 1024) {
    return absl::InvalidArgumentError(absl::StrCat("--local-workers = ", local_workers, ": expected 0..1024"));
  }
  choice.local_threads =
      local_workers > 0 ? local_workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  choice.workers_flag = absl::GetFlag(FLAGS_workers);
  if (choice.workers_flag.empty()) return choice;
  if (local_workers != 0) {
    return absl::InvalidArgumentError(
        "--local-workers and --workers exclude each other: evaluation runs either in this process or on workers");
  }
  choice.distributed = true;
  if (choice.workers_flag == "registered") {
    if (!listen) {
      return absl::InvalidArgumentError("--workers registered needs --listen HOST:PORT (where workers register)");
    }
  } else {
    absl::StatusOr<WorkerSources> sources = ParseWorkerSources(choice.workers_flag);
    if (!sources.ok()) return sources.status();
    choice.sources = *std::move(sources);
  }
  choice.dns_refresh_seconds = absl::GetFlag(FLAGS_dns_refresh);
  if (!(choice.dns_refresh_seconds > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--dns-refresh = ", choice.dns_refresh_seconds, ": expected seconds > 0"));
  }
  choice.remote.worker_timeout_seconds = absl::GetFlag(FLAGS_worker_timeout);
  if (!(choice.remote.worker_timeout_seconds >= 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--worker-timeout = ", choice.remote.worker_timeout_seconds, ": expected seconds >= 0"));
  }
  choice.remote.batch_timeout_seconds = absl::GetFlag(FLAGS_batch_timeout);
  if (!(choice.remote.batch_timeout_seconds > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--batch-timeout = ", choice.remote.batch_timeout_seconds, ": expected seconds > 0"));
  }
  choice.remote.security = security;
  return choice;
}

}  // namespace neuroaction::coordinator
