// MORL-PG, the paper's gradient baseline (README "MORL-PG, the gradient baseline"): one REINFORCE
// learner (reinforce.h) per weight vector of a linear scalarisation, the
// weights spread evenly over the simplex, each with its own 25-32-32-5 ReLU
// policy network of policy::MlpPolicy's architecture and layout (so trained
// policies encode to decision vectors and export like evolved ones).
//
// Equal sample cost. `episode_budget` is the number of episodes on training
// seeds one evolutionary run uses (evaluations x episodes_per_evaluation,
// 1000 x 2 = 2000 in the paper's protocol). Of it, K x E episodes are kept for
// scoring the K trained policies deterministically on E training episodes,
// as the evolutionary runs score theirs; the rest is split evenly over the
// learners, floor((budget - K E) / K) episodes each, in batches of
// batch_episodes (the last one smaller if it does not divide). The plan's
// total_episodes (<= the budget) is what a run records as its sample cost.
//
// Seeds. Everything is a pure function of the run seed:
//  - learner k's initial policy: policy::InitialPolicy (SB3's orthogonal
//    initialisation) from DeriveSeed(run, kPolicyGradient, k, 0);
//  - its action sampling: a std::mt19937_64 seeded with
//    DeriveSeed(run, kPolicyGradient, k, 1), consumed in episode order;
//  - update u (1-based) of every learner drives the episode seeds
//    TrainingSeeds(run, u, batch size of u): common random numbers across
//    learners, as the MOEAs share each generation's seeds.
// Learners are independent, so they train in parallel with results that do
// not depend on the number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/baseline/reinforce.h"
#include "common/highway/env.h"
#include "common/problem/problem_spec.h"
#include "common/problem/local/thread_pool.h"

namespace neuroaction::baseline {

inline constexpr char kMorlPgName[] = "morl-pg";

struct MorlPgSettings {
  // Requested weight vectors; the nearest Das-Dennis set not above it is used
  // (moea::UniformDirections: 10 -> 10 for three objectives). The paper does
  // not give its count.
  int weight_vectors = 10;
  // Total episodes on training seeds, scoring included (see above).
  int64_t episode_budget = 2000;
  // E: training episodes on which each trained policy is scored.
  int scoring_episodes = 2;
  int batch_episodes = 10;
  ReinforceSettings reinforce = {.adam = {.learning_rate = 0.01}, .discount = 1.0};
};

// InvalidArgument naming the first bad setting.
absl::Status ValidateMorlPgSettings(const MorlPgSettings& settings);

// The weight vectors, one per row, each on the simplex of the 3 objectives.
absl::StatusOr<Eigen::MatrixXd> MorlPgWeights(int requested);

struct MorlPgBudget {
  int policies = 0;                   // K
  int64_t episodes_per_policy = 0;    // gradient episodes of each learner
  int updates = 0;                    // batches per learner
  int64_t training_episodes = 0;      // K x episodes_per_policy
  int64_t scoring_episodes = 0;       // K x E
  int64_t total_episodes = 0;         // training + scoring, <= the budget
};

// InvalidArgument when the budget leaves a learner no episode.
absl::StatusOr<MorlPgBudget> PlanMorlPgBudget(const MorlPgSettings& settings, int policies);

// One update of every learner.
struct MorlPgUpdate {
  int update = 0;                    // 1-based
  int64_t training_episodes = 0;     // cumulative over all learners
  std::vector<uint64_t> seeds;       // this update's episode seeds
  Eigen::MatrixXd batch_objectives;  // K x 3: each learner's ReinforceBatch::mean_objectives
  Eigen::VectorXd batch_returns;     // K: each learner's mean scalarised return
};

class MorlPgTrainer {
 public:
  // spec.architecture is the policy trained (the paper's: 32, 32 relu);
  // threads in [1, 1024].
  static absl::StatusOr<std::unique_ptr<MorlPgTrainer>> Create(const problem::ProblemSpec& spec,
                                                               const MorlPgSettings& settings, uint64_t run_seed,
                                                               int threads);

  const Eigen::MatrixXd& weights() const { return weights_; }
  const MorlPgBudget& budget() const { return budget_; }
  int completed_updates() const { return completed_updates_; }
  bool done() const { return completed_updates_ >= budget_.updates; }

  // Every learner's next update; FailedPrecondition when done().
  absl::StatusOr<MorlPgUpdate> RunUpdate();

  // The learners' current decision vectors, one per row (SB3 layout).
  Eigen::MatrixXd Parameters() const;

 private:
  MorlPgTrainer(const problem::ProblemSpec& spec, const MorlPgSettings& settings, uint64_t run_seed, int threads,
                Eigen::MatrixXd weights, MorlPgBudget budget, std::vector<ReinforceLearner> learners);

  problem::ProblemSpec spec_;
  MorlPgSettings settings_;
  uint64_t run_seed_ = 0;
  Eigen::MatrixXd weights_;
  MorlPgBudget budget_;
  std::vector<ReinforceLearner> learners_;
  int completed_updates_ = 0;
  int64_t training_episodes_ = 0;
  std::vector<std::unique_ptr<highway::Env>> envs_;  // one per pool thread
  problem::ThreadPool pool_;
};

}  // namespace neuroaction::baseline
