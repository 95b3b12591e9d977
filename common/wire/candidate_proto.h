// Candidates and their results on the wire. A decision vector travels as a
// packed `repeated double` (8 little-endian IEEE-754 bytes per value, no
// text conversion), so the worker decodes exactly the coordinator's bits:
// -0, subnormals and every last ulp survive, and the evaluation on the far
// side is the one the coordinator would have run itself.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/problem/episode_outcome.h"
#include "proto/v1/evaluation.pb.h"

namespace neuroaction::wire {

// Row `row` of `decisions` into candidate.decision (replacing its contents).
void SetDecision(const Eigen::MatrixXd& decisions, Eigen::Index row, v1::Candidate* candidate);

// The candidate's decision vector, viewing the message's storage.
std::span<const double> DecisionView(const v1::Candidate& candidate);

// One candidate of a request: its id, row `row` of `decisions`, the seeds.
void AddCandidate(uint64_t id, const Eigen::MatrixXd& decisions, Eigen::Index row, std::span<const uint64_t> seeds,
                  v1::EvaluateRequest* request);

// The candidate's decision vectors as rows of one matrix (for
// problem::Evaluator); all must have `dimension` values (checked by
// ValidateCandidates before).
Eigen::MatrixXd DecisionMatrix(std::span<const v1::Candidate* const> candidates, int64_t dimension);

// A worker's answer for one candidate: its objective vector, and its
// per-episode outcomes when the request asked for them (else empty).
v1::CandidateResult CandidateResultToProto(uint64_t id, const Eigen::Vector3d& objectives,
                                           std::span<const problem::EpisodeOutcome> episodes);
// A candidate that could not be evaluated: `error` names why.
v1::CandidateResult CandidateErrorToProto(uint64_t id, const absl::Status& error);

struct CandidateEvaluation {
  Eigen::Vector3d objectives;
  // In the candidate's seed order; empty unless episodes were requested.
  std::vector<problem::EpisodeOutcome> episodes;
};

// The result for `sent`, checked against it: the same id, three finite
// objectives, and (with include_episodes) one valid outcome per sent seed, in
// order, else none. A result carrying an error comes back as an Internal
// status with the worker's message; a malformed one as DataLoss.
absl::StatusOr<CandidateEvaluation> CandidateResultFromProto(const v1::CandidateResult& result,
                                                             const v1::Candidate& sent, bool include_episodes);

}  // namespace neuroaction::wire
