// REINFORCE (Williams 1992) for one policy on one linear scalarisation of
// highway-env's per-step reward vector, the building block of MORL-PG.
//
// Scalarised reward. The objectives are minimised, f = (speed, right_lane,
// collision) = (-s_1 sum high_speed, -s_2 sum right_lane, s_3 sum collision)
// with s = problem::ObjectiveWeights(scaling) ((1, 1, 1) for raw scaling).
// For a weight vector w on the simplex the policy maximises -w.f, i.e. each
// policy step earns
//   r_t = w_1 s_1 high_speed_t + w_2 s_2 right_lane_t - w_3 s_3 collision_t,
// so an episode's scalarised return is exactly -w.f(episode).
//
// One update: the current policy drives one episode per seed of the batch,
// actions drawn from softmax(logits) (policy::MlpPolicy::SampleAction, one
// output of the learner's generator per step); the loss
//   L = -(1/B) sum_i sum_t (G_it - b_t) log pi(a_it | s_it)
// with reward-to-go G_it = sum_{t' >= t} gamma^(t'-t) r_it' and baseline b_t =
// the mean of G_jt over the batch's episodes j that reached step t (an
// episode alone at its step gets advantage 0); one Adam step on L.
// Parameters are kept float32-representable (rounded after every step), so
// the network that drives is exactly the one that is exported.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/baseline/adam.h"
#include "common/baseline/policy_gradient.h"
#include "common/highway/env.h"
#include "common/policy/mlp_policy.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/problem_spec.h"

namespace neuroaction::baseline {

// Per-step reward = coefficients . (high_speed, right_lane, collision).
Eigen::Vector3d ScalarisedRewardCoefficients(const problem::ProblemSpec& spec, const Eigen::Vector3d& weight);

// What an update needs of one sampled episode.
struct SampledEpisode {
  std::vector<float> observations;  // steps x observation_size, row-major
  std::vector<int> actions;         // per step
  std::vector<double> rewards;      // scalarised, per step
  problem::EpisodeOutcome outcome;  // the reward components' sums
};

// One episode of `policy` in `env` from Reset(seed), sampling actions.
absl::StatusOr<SampledEpisode> SampleEpisode(const policy::MlpPolicy& policy, highway::Env& env, uint64_t seed,
                                             const Eigen::Vector3d& reward_coefficients, std::mt19937_64& rng);

// advantages[i][t] = G_it - b_t as documented above.
std::vector<std::vector<double>> BaselineSubtractedReturns(std::span<const SampledEpisode> batch, double discount);

// dL/dparameters for the batch (at least one episode).
Eigen::VectorXd ReinforceLossGradient(const PolicyGradientNetwork& network, std::span<const double> parameters,
                                      std::span<const SampledEpisode> batch, double discount);

struct ReinforceSettings {
  AdamSettings adam;
  // gamma in [0, 1]; 1 = the undiscounted sums the objectives use.
  double discount = 1.0;
};

// The outcome of one update, measured on the episodes it sampled.
struct ReinforceBatch {
  Eigen::Vector3d mean_objectives = Eigen::Vector3d::Zero();  // problem::ObjectivesFromEpisodes of the batch
  double mean_return = 0;  // mean scalarised return
};

class ReinforceLearner {
 public:
  // `initial` must describe spec.architecture in SB3's standard layout.
  static absl::StatusOr<ReinforceLearner> Create(const problem::ProblemSpec& spec, const Eigen::Vector3d& weight,
                                                 const ReinforceSettings& settings,
                                                 const policy::MlpPolicy& initial, uint64_t sampling_seed);

  // Samples one episode per seed with the current policy, then one Adam step.
  absl::StatusOr<ReinforceBatch> Update(highway::Env& env, std::span<const uint64_t> seeds);

  // The current decision vector (SB3 layout, float32 values).
  const Eigen::VectorXd& parameters() const { return parameters_; }
  const Eigen::Vector3d& weight() const { return weight_; }

 private:
  ReinforceLearner(const problem::ProblemSpec& spec, const Eigen::Vector3d& weight,
                   const ReinforceSettings& settings, PolicyGradientNetwork network, Eigen::VectorXd parameters,
                   uint64_t sampling_seed);

  problem::ProblemSpec spec_;
  Eigen::Vector3d weight_;
  Eigen::Vector3d reward_coefficients_;
  ReinforceSettings settings_;
  PolicyGradientNetwork network_;
  Eigen::VectorXd parameters_;
  Adam adam_;
  std::mt19937_64 rng_;
};

}  // namespace neuroaction::baseline
