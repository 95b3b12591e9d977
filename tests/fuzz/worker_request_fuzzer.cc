// Fuzz target: the bytes of a neuroaction.v1.EvaluateRequest as a worker
// receives them, parsed, checked by the request validation and answered by
// the worker's real handler (WorkerService::Evaluate) with a fresh service
// per input, so an outcome never depends on the inputs before it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "common/service/worker_service.h"
#include "common/wire/request_validation.h"
#include "google/protobuf/stubs/logging.h"
#include "grpcpp/server_context.h"
#include "proto/v1/evaluation.pb.h"
#include "spdlog/spdlog.h"

namespace {

// Bounds on the work one input may ask for. Without them a single input
// (the fuzzer learns the problem hash from the comparison that checks it)
// could ask for thousands of episodes of an hour of simulated traffic, and
// the fuzzer would time out in the simulator instead of exploring the
// handler. Inputs over a bound are skipped, not evaluated: the bounds are
// the harness's, the worker's own limits (RequestLimits, ValidateConfig) are
// what the validation under test enforces.
constexpr int kMaxEpisodes = 4;                // candidates x seeds
constexpr double kMaxSimulatedSteps = 200;     // duration x simulation_frequency
constexpr int kMaxVehicles = 10;
constexpr int kMaxLanes = 4;
constexpr int kMaxObservedVehicles = 10;

bool Affordable(const neuroaction::v1::EvaluateRequest& request) {
  int64_t episodes = 0;
  for (const neuroaction::v1::Candidate& candidate : request.candidates()) {
    episodes += candidate.episode_seeds_size();
  }
  if (episodes > kMaxEpisodes) return false;
  if (!request.has_problem()) return true;  // refused: a fresh worker has no cached problem
  const neuroaction::v1::EnvConfig& env = request.problem().env();
  return env.duration() * env.simulation_frequency() <= kMaxSimulatedSteps && env.vehicles_count() <= kMaxVehicles &&
         env.lanes_count() <= kMaxLanes && env.observation().vehicles_count() <= kMaxObservedVehicles;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);  // a refusal logs a warning per input
    google::protobuf::SetLogHandler(nullptr);  // so does a string field that is not UTF-8
    return true;
  }();
  (void)quiet;
  v1::EvaluateRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  if (!Affordable(request)) return 0;

  // The validation alone, as the coordinator's tests call it ...
  (void)wire::CheckProtocolVersion(request.protocol_version());
  (void)wire::ValidateBatchShape(request, wire::RequestLimits{});
  // ... and the handler, which runs it again before any episode.
  service::WorkerOptions options;
  options.threads = 1;
  options.worker_id = "fuzz";
  service::WorkerService worker(options);
  grpc::ServerContext context;
  v1::EvaluateResponse response;
  const grpc::Status status = worker.Evaluate(&context, &request, &response);
  if (status.ok() && response.results_size() != request.candidates_size()) std::abort();  // one result each
  return 0;
}
