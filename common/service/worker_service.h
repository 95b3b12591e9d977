// neuroaction.v1.Worker: evaluates batches of candidates for whoever asks
// (the coordinator's remote evaluator), statelessly apart from a cache of
// recent problems. Every answer is exactly what problem::LocalEvaluator
// gives for the same (problem, vector, seeds) in the coordinator's process.
//
// An Evaluate request is checked in this order, and nothing runs unless all
// checks pass (GetInfo: the token only):
//   bearer token (--token-file)   UNAUTHENTICATED when required and missing
//                                 or wrong (bearer_token.h)
//   protocol_version              FAILED_PRECONDITION when not ours
//   batch shape and size          INVALID_ARGUMENT (wire::ValidateBatchShape)
//   problem, or problem_hash      INVALID_ARGUMENT for a bad spec;
//                                 FAILED_PRECONDITION when the hash does not
//                                 match the problem sent, or the problem was
//                                 left out and the hash is not cached
//   decision vectors              INVALID_ARGUMENT (wire::ValidateDecisions)
// Candidates sharing a seed list are evaluated as one LocalEvaluator batch,
// so the episodes of a batch spread over all threads. A candidate that fails
// (the simulator reports an error, the decoder refuses a value) gets its own
// error in CandidateResult.error; the others are unaffected. One batch runs
// at a time; concurrent requests wait their turn (each batch alone keeps
// every thread busy once it has at least `threads` episodes).
#pragma once

#include <cstddef>
#include <string>

#include "common/service/bearer_token.h"
#include "common/service/problem_cache.h"
#include "common/wire/request_validation.h"
#include "proto/v1/evaluation.grpc.pb.h"

namespace neuroaction::service {

struct WorkerOptions {
  int threads = 1;  // evaluation threads, 1..1024
  size_t cached_problems = 4;
  wire::RequestLimits limits;
  // Reported by GetInfo; the default is host:pid:start time.
  std::string worker_id;
  // The token callers must send; default: none.
  BearerTokenCheck token;
};

// host:pid:unix start time, unique per process.
std::string DefaultWorkerId();

class WorkerService final : public v1::Worker::Service {
 public:
  explicit WorkerService(WorkerOptions options);

  grpc::Status Evaluate(grpc::ServerContext* context, const v1::EvaluateRequest* request,
                        v1::EvaluateResponse* response) override;
  grpc::Status GetInfo(grpc::ServerContext* context, const v1::WorkerInfoRequest* request,
                       v1::WorkerInfo* response) override;

 private:
  // The problem the request is about (checked as above).
  absl::StatusOr<std::shared_ptr<const CachedProblem>> ResolveProblem(const v1::EvaluateRequest& request);
  // Fills `response`, or stops early with CANCELLED once `context` says the
  // caller gave up (its deadline passed, or it cancelled the call because
  // another worker's copy of the batch answered first).
  absl::Status EvaluateCandidates(const CachedProblem& problem, const v1::EvaluateRequest& request,
                                  grpc::ServerContext& context, v1::EvaluateResponse* response);

  const WorkerOptions options_;
  ProblemCache problems_;
};

}  // namespace neuroaction::service
