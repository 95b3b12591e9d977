#include "common/service/worker_service.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <span>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/policy/architecture.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/service/status_conversion.h"
#include "common/wire/candidate_proto.h"
#include "common/problem/problem_spec_hash.h"
#include "common/wire/problem_spec_proto.h"
#include "spdlog/spdlog.h"

namespace neuroaction::service {
namespace {

std::span<const uint64_t> Seeds(const v1::Candidate& candidate) {
  return {candidate.episode_seeds().data(), static_cast<size_t>(candidate.episode_seeds().size())};
}

// Refuses a request: logs why (the caller only sees the status) and answers.
grpc::Status Refuse(const grpc::ServerContext& context, const absl::Status& status) {
  spdlog::warn("refused Evaluate from {}: {}: {}", context.peer(), absl::StatusCodeToString(status.code()),
               std::string(status.message()));
  return ToGrpcStatus(status);
}

}  // namespace

std::string DefaultWorkerId() {
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return absl::StrCat(host[0] != '\0' ? host : "unknown-host", ":", ::getpid(), ":", std::time(nullptr));
}

WorkerService::WorkerService(WorkerOptions options)
    : options_(std::move(options)), problems_(options_.cached_problems, options_.threads) {}

grpc::Status WorkerService::GetInfo(grpc::ServerContext* context, const v1::WorkerInfoRequest*,
                                    v1::WorkerInfo* response) {
  if (grpc::Status denied = options_.token.Check(*context); !denied.ok()) return denied;
  response->set_protocol_version(v1::PROTOCOL_VERSION);
  response->set_threads(options_.threads);
  response->set_worker_id(options_.worker_id.empty() ? DefaultWorkerId() : options_.worker_id);
  response->set_build_version(NEUROACTION_VERSION);
  return grpc::Status::OK;
}

absl::StatusOr<std::shared_ptr<const CachedProblem>> WorkerService::ResolveProblem(
    const v1::EvaluateRequest& request) {
  if (!request.has_problem()) {
    std::shared_ptr<const CachedProblem> cached = problems_.Find(request.problem_hash());
    if (cached == nullptr) {
      return absl::FailedPreconditionError(absl::StrCat("problem_hash ", request.problem_hash(),
                                                        " is not known to this worker: resend with the problem"));
    }
    return cached;
  }
  absl::StatusOr<problem::ProblemSpec> spec = wire::ProblemSpecFromProto(request.problem());
  if (!spec.ok()) return spec.status();
  const std::string hash = problem::ProblemSpecHash(*spec);
  if (hash != request.problem_hash()) {
    return absl::FailedPreconditionError(absl::StrCat("problem_hash ", request.problem_hash(),
                                                      " does not match the problem sent, whose hash is ", hash));
  }
  bool created = false;
  absl::StatusOr<std::shared_ptr<const CachedProblem>> cached = problems_.Insert(hash, *spec, &created);
  if (created) {
    spdlog::info("new problem {}: {}, {} objectives, {} actions", hash,
                 policy::DescribeArchitecture(spec->architecture), problem::ObjectiveScalingName(spec->scaling),
                 spec->stochastic_actions ? "stochastic" : "argmax");
  }
  return cached;
}

grpc::Status WorkerService::Evaluate(grpc::ServerContext* context, const v1::EvaluateRequest* request,
                                     v1::EvaluateResponse* response) {
  const auto start = std::chrono::steady_clock::now();
  if (grpc::Status denied = options_.token.Check(*context); !denied.ok()) return denied;
  if (absl::Status s = wire::CheckProtocolVersion(request->protocol_version()); !s.ok()) return Refuse(*context, s);
  if (absl::Status s = wire::ValidateBatchShape(*request, options_.limits); !s.ok()) return Refuse(*context, s);
  absl::StatusOr<std::shared_ptr<const CachedProblem>> problem = ResolveProblem(*request);
  if (!problem.ok()) return Refuse(*context, problem.status());
  const int64_t dimension = policy::ParameterCount((*problem)->evaluator->spec().architecture);
  if (absl::Status s = wire::ValidateDecisions(*request, dimension); !s.ok()) return Refuse(*context, s);

  // Batches of one problem run at the same time on its evaluator's threads
  // (gRPC calls this on several threads): a batch whose last episodes are
  // running leaves its free threads to the next batch the coordinator queued
  // here, instead of idling at the end of every batch.
  if (absl::Status s = EvaluateCandidates(**problem, *request, *context, response); !s.ok()) {
    spdlog::info("dropped a batch of {} candidates for {}: {}", request->candidates_size(), context->peer(),
                 std::string(s.message()));
    return ToGrpcStatus(s);
  }
  response->set_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  spdlog::debug("evaluated {} candidates for {} in {:.3f} s", request->candidates_size(), context->peer(),
                response->seconds());
  return grpc::Status::OK;
}

absl::Status WorkerService::EvaluateCandidates(const CachedProblem& problem, const v1::EvaluateRequest& request,
                                               grpc::ServerContext& context, v1::EvaluateResponse* response) {
  problem::LocalEvaluator& evaluator = *problem.evaluator;
  const int64_t dimension = policy::ParameterCount(evaluator.spec().architecture);
  const problem::BatchOptions options{.include_episodes = request.include_episodes()};

  // Every candidate's episodes in one parallel loop, each on its own seeds
  // (a coordinator cuts a long seed list into chunks sent as candidates).
  std::vector<const v1::Candidate*> candidates;
  std::vector<std::span<const uint64_t>> seeds;
  candidates.reserve(static_cast<size_t>(request.candidates_size()));
  for (const v1::Candidate& candidate : request.candidates()) {
    candidates.push_back(&candidate);
    seeds.push_back(Seeds(candidate));
  }
  // Asked on this (gRPC's handler) thread, the one its sync API allows.
  absl::StatusOr<problem::BatchEvaluation> batch = evaluator.EvaluateEach(
      wire::DecisionMatrix(candidates, dimension), seeds, options, [&context] { return context.IsCancelled(); });
  if (!batch.ok() && batch.status().code() == absl::StatusCode::kCancelled) return batch.status();

  std::vector<v1::CandidateResult> results(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) {
    const v1::Candidate& candidate = *candidates[k];
    v1::CandidateResult& result = results[k];
    if (batch.ok()) {
      const Eigen::Vector3d objectives = batch->objectives.row(static_cast<Eigen::Index>(k)).transpose();
      result = options.include_episodes ? wire::CandidateResultToProto(candidate.id(), objectives, batch->episodes[k])
                                        : wire::CandidateResultToProto(candidate.id(), objectives, {});
      continue;
    }
    // The batch stops at its first failing row; find out which candidates
    // fail and why, one by one (the same pure function, so the ones that
    // succeed give the batch's values).
    absl::StatusOr<problem::PolicyEvaluation> alone =
        problem::EvaluatePolicy(evaluator.spec(), wire::DecisionView(candidate), seeds[k]);
    if (!alone.ok()) {
      spdlog::warn("candidate {} failed: {}", candidate.id(), std::string(alone.status().message()));
      result = wire::CandidateErrorToProto(candidate.id(), alone.status());
    } else {
      result = options.include_episodes
                   ? wire::CandidateResultToProto(candidate.id(), alone->objectives, alone->episodes)
                   : wire::CandidateResultToProto(candidate.id(), alone->objectives, {});
    }
  }
  response->mutable_results()->Reserve(request.candidates_size());
  for (v1::CandidateResult& result : results) *response->add_results() = std::move(result);
  return absl::OkStatus();
}

}  // namespace neuroaction::service
