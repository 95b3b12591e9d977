#include "tools/neuroaction-status/status_report.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace neuroaction::status {

nlohmann::ordered_json StatusJson(const v1::RunStatus& status) {
  nlohmann::ordered_json json;
  json["run_id"] = status.run_id();
  json["state"] = status.state();
  json["algorithm"] = status.algorithm();
  json["generation"] = status.generation();
  json["generations"] = status.generations();
  json["evaluations"] = status.evaluations();
  json["evaluations_budget"] = status.evaluations_budget();
  json["hypervolume"] = status.hypervolume();
  json["front_size"] = status.front_size();
  json["eta_seconds"] = status.eta_seconds();
  json["checkpoint_generation"] = status.checkpoint_generation();
  json["workers"] = nlohmann::ordered_json::array();
  for (const v1::WorkerStatus& worker : status.workers()) {
    nlohmann::ordered_json entry;
    entry["address"] = worker.address();
    entry["state"] = worker.state();
    entry["threads"] = worker.threads();
    entry["in_flight"] = worker.in_flight();
    entry["completed"] = worker.completed();
    entry["failed"] = worker.failed();
    entry["evaluations_per_s"] = worker.evaluations_per_s();
    json["workers"].push_back(std::move(entry));
  }
  return json;
}

namespace {

std::string Duration(double seconds) {
  if (seconds <= 0) return "-";
  const auto total = static_cast<int64_t>(seconds + 0.5);
  if (total < 60) return absl::StrCat(total, " s");
  if (total < 3600) return absl::StrFormat("%d min %02d s", total / 60, total % 60);
  return absl::StrFormat("%d h %02d min", total / 3600, (total / 60) % 60);
}

}  // namespace

std::string StatusTable(const v1::RunStatus& status) {
  std::string out;
  absl::StrAppendFormat(&out, "run         %s (%s)\n", status.run_id(), status.algorithm());
  absl::StrAppendFormat(&out, "state       %s\n", status.state());
  if (!status.error().empty()) absl::StrAppendFormat(&out, "error       %s\n", status.error());
  absl::StrAppendFormat(&out, "generation  %d of %d (checkpoint: %d)\n", status.generation(), status.generations(),
                        status.checkpoint_generation());
  absl::StrAppendFormat(&out, "evaluations %d of %d\n", status.evaluations(), status.evaluations_budget());
  absl::StrAppendFormat(&out, "front       %d policies, hypervolume %.6g\n", status.front_size(),
                        status.hypervolume());
  absl::StrAppendFormat(&out, "eta         %s\n", Duration(status.eta_seconds()));
  if (status.workers().empty()) {
    absl::StrAppend(&out, "workers     none\n");
    return out;
  }
  size_t width = std::string("address").size();
  for (const v1::WorkerStatus& worker : status.workers()) width = std::max(width, worker.address().size());
  const int w = static_cast<int>(width);
  absl::StrAppendFormat(&out, "\n%-*s  %-10s %7s %9s %10s %7s %8s\n", w, "address", "state", "threads", "in_flight",
                        "completed", "failed", "evals/s");
  for (const v1::WorkerStatus& worker : status.workers()) {
    absl::StrAppendFormat(&out, "%-*s  %-10s %7d %9d %10d %7d %8.1f\n", w, worker.address(), worker.state(),
                          worker.threads(), worker.in_flight(), worker.completed(), worker.failed(),
                          worker.evaluations_per_s());
  }
  return out;
}

}  // namespace neuroaction::status
