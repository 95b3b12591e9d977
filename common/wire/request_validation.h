// The checks every Evaluate request passes before any episode runs, so that
// a malformed request is answered INVALID_ARGUMENT (naming the field, the
// value and the limit) and another protocol version FAILED_PRECONDITION,
// never a result computed from bad input.
#pragma once

#include <cstdint>

#include "absl/status/status.h"
#include "proto/v1/evaluation.pb.h"

namespace neuroaction::wire {

// gRPC's message size cap, for servers and the channels that talk to them:
// beyond it gRPC itself refuses the message (RESOURCE_EXHAUSTED) before any
// of our code sees it. Twice RequestLimits' default request size, so a
// request between the two gets our INVALID_ARGUMENT naming the sizes.
inline constexpr int kMaxMessageBytes = 64 << 20;

struct RequestLimits {
  // 1024 candidates of the paper's 2053-weight policy are 16.8 MB.
  int max_candidates = 1024;
  int max_seeds_per_candidate = 1024;
  int64_t max_request_bytes = int64_t{32} << 20;
};

// FailedPrecondition unless `version` is v1::PROTOCOL_VERSION.
absl::Status CheckProtocolVersion(uint32_t version);

// What can be checked without the problem: a problem_hash, at least one and
// at most max_candidates candidates, each with 1..max_seeds_per_candidate
// seeds, and at most max_request_bytes in all. InvalidArgument otherwise.
absl::Status ValidateBatchShape(const v1::EvaluateRequest& request, const RequestLimits& limits);

// Every decision vector has `dimension` values (the problem's parameter
// count), all finite. InvalidArgument naming the candidate otherwise.
absl::Status ValidateDecisions(const v1::EvaluateRequest& request, int64_t dimension);

}  // namespace neuroaction::wire
