// problem::EpisodeOutcome <-> neuroaction.v1.EpisodeOutcome, field for
// field, doubles bit for bit.
#pragma once

#include "absl/status/statusor.h"
#include "common/problem/episode_outcome.h"
#include "proto/v1/evaluation.pb.h"

namespace neuroaction::wire {

void EpisodeOutcomeToProto(const problem::EpisodeOutcome& outcome, v1::EpisodeOutcome* message);

// InvalidArgument for what no rollout produces: fewer than one step, a
// non-finite sum, or an episode both crashed and truncated.
absl::StatusOr<problem::EpisodeOutcome> EpisodeOutcomeFromProto(const v1::EpisodeOutcome& message);

}  // namespace neuroaction::wire
