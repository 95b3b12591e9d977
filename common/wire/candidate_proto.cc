#include "common/wire/candidate_proto.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/problem/objectives.h"
#include "common/wire/episode_outcome_proto.h"

namespace neuroaction::wire {

void SetDecision(const Eigen::MatrixXd& decisions, Eigen::Index row, v1::Candidate* candidate) {
  google::protobuf::RepeatedField<double>& values = *candidate->mutable_decision();
  values.Resize(static_cast<int>(decisions.cols()), 0.0);
  double* out = values.mutable_data();
  for (Eigen::Index column = 0; column < decisions.cols(); ++column) out[column] = decisions(row, column);
}

std::span<const double> DecisionView(const v1::Candidate& candidate) {
  return {candidate.decision().data(), static_cast<size_t>(candidate.decision_size())};
}

void AddCandidate(uint64_t id, const Eigen::MatrixXd& decisions, Eigen::Index row, std::span<const uint64_t> seeds,
                  v1::EvaluateRequest* request) {
  v1::Candidate& candidate = *request->add_candidates();
  candidate.set_id(id);
  SetDecision(decisions, row, &candidate);
  candidate.mutable_episode_seeds()->Add(seeds.begin(), seeds.end());
}

Eigen::MatrixXd DecisionMatrix(std::span<const v1::Candidate* const> candidates, int64_t dimension) {
  Eigen::MatrixXd decisions(static_cast<Eigen::Index>(candidates.size()), dimension);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const std::span<const double> values = DecisionView(*candidates[i]);
    for (int64_t column = 0; column < dimension; ++column) {
      decisions(static_cast<Eigen::Index>(i), column) = values[static_cast<size_t>(column)];
    }
  }
  return decisions;
}

v1::CandidateResult CandidateResultToProto(uint64_t id, const Eigen::Vector3d& objectives,
                                           std::span<const problem::EpisodeOutcome> episodes) {
  v1::CandidateResult result;
  result.set_id(id);
  for (int k = 0; k < problem::kObjectiveCount; ++k) result.add_objectives(objectives[k]);
  for (const problem::EpisodeOutcome& episode : episodes) EpisodeOutcomeToProto(episode, result.add_episodes());
  return result;
}

v1::CandidateResult CandidateErrorToProto(uint64_t id, const absl::Status& error) {
  v1::CandidateResult result;
  result.set_id(id);
  result.set_error(error.message().empty() ? absl::StrCat(absl::StatusCodeToString(error.code()), " (no message)")
                                           : std::string(error.message()));
  return result;
}

absl::StatusOr<CandidateEvaluation> CandidateResultFromProto(const v1::CandidateResult& result,
                                                             const v1::Candidate& sent, bool include_episodes) {
  const std::string name = absl::StrCat("result for candidate ", sent.id());
  if (result.id() != sent.id()) {
    return absl::DataLossError(absl::StrCat(name, ": carries id ", result.id(), ", expected ", sent.id()));
  }
  if (!result.error().empty()) return absl::InternalError(absl::StrCat(name, ": worker error: ", result.error()));
  if (result.objectives_size() != problem::kObjectiveCount) {
    return absl::DataLossError(absl::StrCat(name, ": ", result.objectives_size(), " objectives, expected ",
                                            problem::kObjectiveCount));
  }
  CandidateEvaluation evaluation;
  for (int k = 0; k < problem::kObjectiveCount; ++k) {
    const double value = result.objectives(k);
    if (!std::isfinite(value)) {
      return absl::DataLossError(
          absl::StrCat(name, ": objective ", std::string(problem::kObjectiveNames[static_cast<size_t>(k)]), " = ", value,
                       ", expected a finite number"));
    }
    evaluation.objectives[k] = value;
  }
  const int expected_episodes = include_episodes ? sent.episode_seeds_size() : 0;
  if (result.episodes_size() != expected_episodes) {
    return absl::DataLossError(absl::StrCat(name, ": ", result.episodes_size(), " episode outcomes, expected ",
                                            expected_episodes));
  }
  evaluation.episodes.reserve(static_cast<size_t>(expected_episodes));
  for (int j = 0; j < expected_episodes; ++j) {
    absl::StatusOr<problem::EpisodeOutcome> outcome = EpisodeOutcomeFromProto(result.episodes(j));
    if (!outcome.ok()) return absl::DataLossError(absl::StrCat(name, ": ", outcome.status().message()));
    if (outcome->seed != sent.episode_seeds(j)) {
      return absl::DataLossError(absl::StrCat(name, ": episode ", j, " has seed ", outcome->seed, ", expected ",
                                              sent.episode_seeds(j)));
    }
    evaluation.episodes.push_back(*outcome);
  }
  return evaluation;
}

}  // namespace neuroaction::wire
