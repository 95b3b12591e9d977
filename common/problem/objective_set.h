// Which quantities of an episode set the MOEA optimises (ExperimentConfig
// "objective_set"), computed from an evaluator's paper objectives and, where
// needed, its per-episode outcomes, so every Evaluator (local or remote)
// serves every set unchanged. All minimised.
//   paper                 f = (speed, right_lane, collision)          (the paper's)
//   collision-constraint  f = (speed, right_lane), collision a hard constraint:
//                         violation = the collision objective, 0 = no crash in
//                         any episode (constrained domination, Deb 2002)
//   lane-changes          f = (speed, right_lane, collision, lane_changes),
//                         lane_changes = (1/E) sum_j lane changes of episode j
// A set's stored columns (summary.json front_train / front_test, front.csv)
// are `columns`: the objectives and, for the constrained set, the constraint
// after them, so a front is read and selected from the same way for every set.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/highway/config.h"
#include "common/problem/evaluator.h"
#include "common/problem/objectives.h"

namespace neuroaction::problem {

enum class ObjectiveSet { kPaper, kCollisionConstraint, kLaneChanges };

// "paper", "collision-constraint", "lane-changes".
std::string ObjectiveSetName(ObjectiveSet set);
absl::StatusOr<ObjectiveSet> ParseObjectiveSet(std::string_view name);

// The MOEA's objectives (2, 3 or 4 names).
std::vector<std::string> ObjectiveNamesOf(ObjectiveSet set);
// Names of the hard constraints ({"collision"} or none).
std::vector<std::string> ConstraintNamesOf(ObjectiveSet set);
// Objectives then constraints: the stored columns of a front.
std::vector<std::string> ColumnNamesOf(ObjectiveSet set);
// Whether the set needs per-episode outcomes from the evaluator.
bool NeedsEpisodes(ObjectiveSet set);

// The default hypervolume reference point over the set's objectives, the
// worst achievable vector: paper (0, 0, w_c); collision-constraint (0, 0);
// lane-changes (0, 0, w_c, duration) (at most one lane change per policy
// step). Only feasible points count towards a constrained set's HV.
Eigen::VectorXd DefaultObjectiveSetReference(ObjectiveSet set, ObjectiveScaling scaling,
                                             const highway::EnvConfig& env);

// A batch in the set's terms: objectives(i, k) over ObjectiveNamesOf; the
// constraint violation per row (empty for an unconstrained set); columns =
// objectives then constraints (ColumnNamesOf).
struct SetEvaluation {
  Eigen::MatrixXd objectives;
  Eigen::VectorXd violations;
  Eigen::MatrixXd columns;
};

// InvalidArgument when the set needs episodes and `batch` has none, or the
// paper objectives are not 3 columns.
absl::StatusOr<SetEvaluation> ApplyObjectiveSet(ObjectiveSet set, const BatchEvaluation& batch);

}  // namespace neuroaction::problem
