#include "common/problem/objective_set.h"

#include "absl/strings/str_cat.h"

namespace neuroaction::problem {

std::string ObjectiveSetName(ObjectiveSet set) {
  switch (set) {
    case ObjectiveSet::kPaper:
      return "paper";
    case ObjectiveSet::kCollisionConstraint:
      return "collision-constraint";
    case ObjectiveSet::kLaneChanges:
      return "lane-changes";
  }
  return "paper";
}

absl::StatusOr<ObjectiveSet> ParseObjectiveSet(std::string_view name) {
  for (ObjectiveSet set : {ObjectiveSet::kPaper, ObjectiveSet::kCollisionConstraint, ObjectiveSet::kLaneChanges}) {
    if (name == ObjectiveSetName(set)) return set;
  }
  return absl::InvalidArgumentError(absl::StrCat("objective set '", std::string(name),
                                                 "' is unknown, expected paper, collision-constraint or lane-changes"));
}

std::vector<std::string> ObjectiveNamesOf(ObjectiveSet set) {
  switch (set) {
    case ObjectiveSet::kPaper:
      return {"speed", "right_lane", "collision"};
    case ObjectiveSet::kCollisionConstraint:
      return {"speed", "right_lane"};
    case ObjectiveSet::kLaneChanges:
      return {"speed", "right_lane", "collision", "lane_changes"};
  }
  return {};
}

std::vector<std::string> ConstraintNamesOf(ObjectiveSet set) {
  if (set == ObjectiveSet::kCollisionConstraint) return {"collision"};
  return {};
}

std::vector<std::string> ColumnNamesOf(ObjectiveSet set) {
  std::vector<std::string> names = ObjectiveNamesOf(set);
  for (std::string& name : ConstraintNamesOf(set)) names.push_back(std::move(name));
  return names;
}

bool NeedsEpisodes(ObjectiveSet set) { return set == ObjectiveSet::kLaneChanges; }

Eigen::VectorXd DefaultObjectiveSetReference(ObjectiveSet set, ObjectiveScaling scaling,
                                             const highway::EnvConfig& env) {
  const Eigen::Vector3d paper = DefaultReferencePoint(scaling, env);
  switch (set) {
    case ObjectiveSet::kPaper:
      return paper;
    case ObjectiveSet::kCollisionConstraint:
      return paper.head<2>();
    case ObjectiveSet::kLaneChanges: {
      Eigen::VectorXd reference(4);
      reference << paper, static_cast<double>(env.duration);
      return reference;
    }
  }
  return paper;
}

absl::StatusOr<SetEvaluation> ApplyObjectiveSet(ObjectiveSet set, const BatchEvaluation& batch) {
  const Eigen::MatrixXd& paper = batch.objectives;
  if (paper.cols() != kObjectiveCount) {
    return absl::InvalidArgumentError(absl::StrCat("objective set ", ObjectiveSetName(set), ": the evaluator gave ",
                                                   paper.cols(), " objectives, expected ", kObjectiveCount));
  }
  SetEvaluation result;
  switch (set) {
    case ObjectiveSet::kPaper:
      result.objectives = paper;
      result.columns = paper;
      return result;
    case ObjectiveSet::kCollisionConstraint:
      result.objectives = paper.leftCols(2);
      result.violations = paper.col(2);
      result.columns = paper;
      return result;
    case ObjectiveSet::kLaneChanges:
      break;
  }
  if (batch.episodes.size() != static_cast<size_t>(paper.rows())) {
    return absl::InvalidArgumentError(absl::StrCat("objective set lane-changes: ", batch.episodes.size(),
                                                   " rows of episode outcomes for ", paper.rows(),
                                                   " objective vectors, expected one per vector"));
  }
  result.objectives.resize(paper.rows(), 4);
  for (Eigen::Index i = 0; i < paper.rows(); ++i) {
    const std::vector<EpisodeOutcome>& episodes = batch.episodes[static_cast<size_t>(i)];
    if (episodes.empty()) {
      return absl::InvalidArgumentError(absl::StrCat("objective set lane-changes: row ", i, " has no episodes"));
    }
    // Summed in seed order from 0.0, then divided by E, as the other objectives.
    double lane_changes = 0.0;
    for (const EpisodeOutcome& episode : episodes) lane_changes += static_cast<double>(episode.lane_changes);
    result.objectives.row(i) << paper.row(i), lane_changes / static_cast<double>(episodes.size());
  }
  result.columns = result.objectives;
  return result;
}

}  // namespace neuroaction::problem
