// The checks an Evaluate request passes before any episode runs: exact
// messages naming the candidate, the value and the limit.
#include "common/wire/request_validation.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::wire {
namespace {

constexpr int kDimension = 4;

v1::EvaluateRequest GoodRequest() {
  v1::EvaluateRequest request;
  request.set_protocol_version(v1::PROTOCOL_VERSION);
  request.set_problem_hash("fnv1a64:0000000000000001");
  for (uint64_t id : {10, 11}) {
    v1::Candidate& candidate = *request.add_candidates();
    candidate.set_id(id);
    for (int j = 0; j < kDimension; ++j) candidate.add_decision(0.25 * j);
    candidate.add_episode_seeds(id);
  }
  return request;
}

TEST(RequestValidation, ProtocolVersionOtherThanOneIsFailedPrecondition) {
  EXPECT_TRUE(CheckProtocolVersion(1).ok());
  EXPECT_EQ(CheckProtocolVersion(0), absl::FailedPreconditionError("protocol_version = 0: this worker speaks version 1"));
  EXPECT_EQ(CheckProtocolVersion(2).code(), absl::StatusCode::kFailedPrecondition);
}

TEST(RequestValidation, GoodRequestPasses) {
  EXPECT_TRUE(ValidateBatchShape(GoodRequest(), RequestLimits{}).ok());
  EXPECT_TRUE(ValidateDecisions(GoodRequest(), kDimension).ok());
}

TEST(RequestValidation, MalformedRequestsAreInvalidArgumentNamingTheCandidate) {
  struct Case {
    std::string name;
    std::function<void(v1::EvaluateRequest&)> apply;
    std::string error;
  };
  RequestLimits limits;
  limits.max_candidates = 3;
  limits.max_seeds_per_candidate = 2;
  limits.max_request_bytes = 1000;
  const std::vector<Case> cases = {
      {"no hash", [](v1::EvaluateRequest& r) { r.clear_problem_hash(); },
       "problem_hash is empty: expected the ProblemSpecHash of the problem"},
      {"empty batch", [](v1::EvaluateRequest& r) { r.clear_candidates(); },
       "candidates is empty: expected a batch of at least one candidate"},
      {"too many candidates",
       [](v1::EvaluateRequest& r) {
         r.add_candidates()->add_episode_seeds(1);
         r.add_candidates()->add_episode_seeds(1);
       },
       "candidates: 4 in one batch, over the limit of 3"},
      {"no seeds", [](v1::EvaluateRequest& r) { r.mutable_candidates(1)->clear_episode_seeds(); },
       "candidates[1] (id 11): episode_seeds is empty, expected at least one seed"},
      {"too many seeds",
       [](v1::EvaluateRequest& r) {
         r.mutable_candidates(0)->add_episode_seeds(2);
         r.mutable_candidates(0)->add_episode_seeds(3);
       },
       "candidates[0] (id 10): 3 episode_seeds, over the limit of 2 per candidate"},
      // 200 packed doubles are 1600 bytes; tags, lengths, ids and seeds the rest.
      {"oversized", [](v1::EvaluateRequest& r) { r.mutable_candidates(0)->mutable_decision()->Resize(200, 1.0); },
       "request is 1680 bytes, over the limit of 1000: send smaller batches"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    v1::EvaluateRequest request = GoodRequest();
    c.apply(request);
    EXPECT_EQ(ValidateBatchShape(request, limits), absl::InvalidArgumentError(c.error));
  }
}

TEST(RequestValidation, DecisionsOfTheWrongLengthOrNotFiniteAreInvalidArgument) {
  v1::EvaluateRequest request = GoodRequest();
  request.mutable_candidates(1)->add_decision(1.0);
  EXPECT_EQ(ValidateDecisions(request, kDimension),
            absl::InvalidArgumentError(
                "candidates[1] (id 11): decision has 5 values, expected 4 (the problem's parameter count)"));
  request = GoodRequest();
  request.mutable_candidates(0)->set_decision(2, std::nan(""));
  EXPECT_EQ(ValidateDecisions(request, kDimension),
            absl::InvalidArgumentError("candidates[0] (id 10): decision[2] = nan, expected a finite number"));
  request = GoodRequest();
  request.mutable_candidates(1)->set_decision(3, -HUGE_VAL);
  EXPECT_EQ(ValidateDecisions(request, kDimension),
            absl::InvalidArgumentError("candidates[1] (id 11): decision[3] = -inf, expected a finite number"));
}

}  // namespace
}  // namespace neuroaction::wire
