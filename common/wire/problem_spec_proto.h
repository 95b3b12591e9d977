// problem::ProblemSpec <-> neuroaction.v1.ProblemSpec. The round trip is
// exact: every EnvConfig field (optional ones stay unset or set), the
// architecture, the objective scaling and the action mode come back equal,
// doubles bit for bit. The message side is untrusted input, so the way in
// validates everything and names the offending field ("problem.env.duration",
// "problem.env.observation.features[2]", ...).
#pragma once

#include "absl/status/statusor.h"
#include "common/problem/problem_spec.h"
#include "proto/v1/problem.pb.h"

namespace neuroaction::wire {

v1::ProblemSpec ProblemSpecToProto(const problem::ProblemSpec& spec);

// InvalidArgument for a missing sub-message (env, env.observation,
// env.action, architecture: a spec is always sent whole), an unknown feature,
// activation or scaling name, a reward_speed_range that is not [low, high], a
// non-finite number, or a spec that fails problem::ValidateProblemSpec.
absl::StatusOr<problem::ProblemSpec> ProblemSpecFromProto(const v1::ProblemSpec& message);

}  // namespace neuroaction::wire
