// The MORL-PG baseline (common/baseline/morl_pg.h) as a run of the ordinary
// experiment layout, so its directory has the same files as an evolutionary
// run's and reports read both alike.
//
// Its settings are those of the evolutionary runs it is compared with (env,
// seed, E, test seeds, scaling, reference point) with algorithm "morl-pg",
// the baseline's own network (25 -> 32 relu -> 32 relu -> 5 by default) and
// population = the number of weight vectors. The run:
//  1. trains the K learners, update u on TrainingSeeds(seed, u, batch);
//  2. scores each trained policy deterministically (argmax) through the
//     evaluator on E training episodes, TrainingSeeds(seed, updates + 1, E),
//     as a MOEA scores a generation;
//  3. keeps the non-dominated distinct policies (ExtractFront) and
//     re-evaluates them on the held-out test seeds (ScoreFront), exactly as
//     RunExperiment does.
// Its history (generations.csv) has one row per update, with the HV of the K
// learners' batch-mean objective vectors (stochastic policies, training
// episodes) and evaluations = episodes so far / E, then one row for the
// scoring with the front's HV, so the last row's evaluations is the sample
// cost in evaluations (1000 in the paper's protocol) and its hv is hv_train.
#pragma once

#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/baseline/morl_pg.h"
#include "common/policy/architecture.h"
#include "common/problem/evaluator.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator {

// The baseline's network; the paper's is two hidden layers of 32 ReLU units.
struct MorlPgNetwork {
  std::vector<int> hidden_sizes = {32, 32};
  policy::Activation activation = policy::Activation::kRelu;
};

// `comparison`'s settings turned into the baseline's (see above). The
// weight-vector count comes from `morl_pg`.
absl::StatusOr<ExperimentSettings> MorlPgRunSettings(const ExperimentSettings& comparison,
                                                     const baseline::MorlPgSettings& morl_pg,
                                                     const MorlPgNetwork& network);

struct MorlPgRun {
  ExperimentResult result;
  baseline::MorlPgBudget budget;
  Eigen::MatrixXd weights;          // K x 3; row k = learner k's weight vector
  std::vector<int> front_learners;  // the learner of each front member
};

// `settings` from MorlPgRunSettings; `evaluator` must evaluate
// settings.problem; `threads` train the learners in parallel (results do not
// depend on it). The policies are scored on settings.episodes_per_evaluation
// episodes whatever morl_pg.scoring_episodes says.
absl::StatusOr<MorlPgRun> RunMorlPg(const ExperimentSettings& settings, const baseline::MorlPgSettings& morl_pg,
                                    problem::Evaluator& evaluator, int threads);

// The settings as the suite file spells them.
nlohmann::ordered_json MorlPgSettingsJson(const baseline::MorlPgSettings& morl_pg, const MorlPgNetwork& network);

// summary.json's "baseline" block: MorlPgSettingsJson plus "method",
// "policies", "updates", "training_episodes" (gradient episodes),
// "scoring_episodes", "total_episodes", "weights" (row k = learner k) and
// "front_weights" (entry i = front member i's weight vector).
nlohmann::ordered_json MorlPgSummary(const baseline::MorlPgSettings& morl_pg, const MorlPgNetwork& network,
                                     const MorlPgRun& run);

}  // namespace neuroaction::coordinator
