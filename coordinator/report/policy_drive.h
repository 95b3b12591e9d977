// Driving a stored policy file again (`neuroaction drive`, the report's
// frame strips): the policy is evaluated through problem::EvaluatePolicy,
// the same function every evaluator calls, so driving a front policy on its
// run's test seeds gives its front_test entry bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::coordinator::report {

// Reads a policy file (ours, or SB3's state_dict saved with
// safetensors.torch.save_file; architecture from the metadata or inferred,
// see common/policy/policy_file.h) and checks that its input and output
// sizes fit `spec`'s env. InvalidArgument naming the file otherwise.
absl::StatusOr<policy::MlpPolicy> LoadPolicyFor(const std::string& path, const problem::ProblemSpec& spec);

// The policy on every seed, episodes in seed order.
absl::StatusOr<problem::PolicyEvaluation> DrivePolicy(const policy::MlpPolicy& policy, problem::ProblemSpec spec,
                                                      std::span<const uint64_t> seeds);

// One episode of `policy` from reset(seed) to its end as a frame strip PNG:
// the reset frame and every `step_interval`-th step after it, plus the last
// step, `columns` frames a row, each captioned with its step and action.
absl::Status RenderPolicyStrip(const policy::MlpPolicy& policy, const problem::ProblemSpec& spec, uint64_t seed,
                               int step_interval, int columns, const std::string& png_path);

}  // namespace neuroaction::coordinator::report
