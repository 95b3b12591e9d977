#include "common/wire/request_validation.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"

namespace neuroaction::wire {
namespace {

std::string CandidateName(const v1::EvaluateRequest& request, int index) {
  return absl::StrCat("candidates[", index, "] (id ", request.candidates(index).id(), ")");
}

}  // namespace

absl::Status CheckProtocolVersion(uint32_t version) {
  if (version == static_cast<uint32_t>(v1::PROTOCOL_VERSION)) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat("protocol_version = ", version, ": this worker speaks version ",
                                                    static_cast<int>(v1::PROTOCOL_VERSION)));
}

absl::Status ValidateBatchShape(const v1::EvaluateRequest& request, const RequestLimits& limits) {
  const int64_t bytes = static_cast<int64_t>(request.ByteSizeLong());
  if (bytes > limits.max_request_bytes) {
    return absl::InvalidArgumentError(absl::StrCat("request is ", bytes, " bytes, over the limit of ",
                                                   limits.max_request_bytes, ": send smaller batches"));
  }
  if (request.problem_hash().empty()) {
    return absl::InvalidArgumentError("problem_hash is empty: expected the ProblemSpecHash of the problem");
  }
  if (request.candidates_size() == 0) {
    return absl::InvalidArgumentError("candidates is empty: expected a batch of at least one candidate");
  }
  if (request.candidates_size() > limits.max_candidates) {
    return absl::InvalidArgumentError(absl::StrCat("candidates: ", request.candidates_size(),
                                                   " in one batch, over the limit of ", limits.max_candidates));
  }
  for (int i = 0; i < request.candidates_size(); ++i) {
    const int seeds = request.candidates(i).episode_seeds_size();
    if (seeds == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(CandidateName(request, i), ": episode_seeds is empty, expected at least one seed"));
    }
    if (seeds > limits.max_seeds_per_candidate) {
      return absl::InvalidArgumentError(absl::StrCat(CandidateName(request, i), ": ", seeds,
                                                     " episode_seeds, over the limit of ",
                                                     limits.max_seeds_per_candidate, " per candidate"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateDecisions(const v1::EvaluateRequest& request, int64_t dimension) {
  for (int i = 0; i < request.candidates_size(); ++i) {
    const v1::Candidate& candidate = request.candidates(i);
    if (candidate.decision_size() != dimension) {
      return absl::InvalidArgumentError(absl::StrCat(CandidateName(request, i), ": decision has ",
                                                     candidate.decision_size(), " values, expected ", dimension,
                                                     " (the problem's parameter count)"));
    }
    for (int j = 0; j < candidate.decision_size(); ++j) {
      if (!std::isfinite(candidate.decision(j))) {
        return absl::InvalidArgumentError(absl::StrCat(CandidateName(request, i), ": decision[", j,
                                                       "] = ", candidate.decision(j), ", expected a finite number"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace neuroaction::wire
