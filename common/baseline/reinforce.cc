#include "common/baseline/reinforce.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/metrics/number_format.h"
#include "common/policy/encoding.h"
#include "common/problem/objectives.h"

namespace neuroaction::baseline {

Eigen::Vector3d ScalarisedRewardCoefficients(const problem::ProblemSpec& spec, const Eigen::Vector3d& weight) {
  const Eigen::Vector3d scale = problem::ObjectiveWeights(spec.scaling, spec.env);
  return Eigen::Vector3d(weight[0] * scale[0], weight[1] * scale[1], -weight[2] * scale[2]);
}

absl::StatusOr<SampledEpisode> SampleEpisode(const policy::MlpPolicy& policy, highway::Env& env, uint64_t seed,
                                             const Eigen::Vector3d& reward_coefficients, std::mt19937_64& rng) {
  SampledEpisode episode;
  absl::StatusOr<problem::EpisodeOutcome> outcome = problem::DriveEpisode(
      env, seed,
      [&](std::span<const float> observation) -> absl::StatusOr<int> {
        absl::StatusOr<int> action = policy.SampleAction(observation, rng);
        if (!action.ok()) return action.status();
        episode.observations.insert(episode.observations.end(), observation.begin(), observation.end());
        episode.actions.push_back(*action);
        return action;
      },
      [&](const highway::StepResult& step) {
        episode.rewards.push_back(reward_coefficients[0] * step.rewards.high_speed +
                                  reward_coefficients[1] * step.rewards.right_lane +
                                  reward_coefficients[2] * step.rewards.collision);
      });
  if (!outcome.ok()) return outcome.status();
  episode.outcome = *outcome;
  return episode;
}

std::vector<std::vector<double>> BaselineSubtractedReturns(std::span<const SampledEpisode> batch, double discount) {
  std::vector<std::vector<double>> returns(batch.size());
  size_t longest = 0;
  for (size_t i = 0; i < batch.size(); ++i) {
    const std::vector<double>& rewards = batch[i].rewards;
    returns[i].assign(rewards.size(), 0.0);
    double to_go = 0.0;
    for (size_t t = rewards.size(); t-- > 0;) {
      to_go = rewards[t] + discount * to_go;
      returns[i][t] = to_go;
    }
    longest = std::max(longest, rewards.size());
  }
  for (size_t t = 0; t < longest; ++t) {
    double sum = 0.0;
    int reached = 0;
    for (const std::vector<double>& episode : returns) {
      if (t < episode.size()) {
        sum += episode[t];
        ++reached;
      }
    }
    const double baseline = sum / reached;
    for (std::vector<double>& episode : returns) {
      if (t < episode.size()) episode[t] -= baseline;
    }
  }
  return returns;
}

Eigen::VectorXd ReinforceLossGradient(const PolicyGradientNetwork& network, std::span<const double> parameters,
                                      std::span<const SampledEpisode> batch, double discount) {
  const std::vector<std::vector<double>> advantages = BaselineSubtractedReturns(batch, discount);
  const size_t observation_size = static_cast<size_t>(network.architecture().observation_size);
  const double scale = -1.0 / static_cast<double>(batch.size());
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(network.parameter_count());
  for (size_t i = 0; i < batch.size(); ++i) {
    const SampledEpisode& episode = batch[i];
    for (size_t t = 0; t < episode.actions.size(); ++t) {
      if (advantages[i][t] == 0.0) continue;  // contributes nothing
      const std::span<const float> observation(episode.observations.data() + t * observation_size, observation_size);
      network.AccumulateLogProbabilityGradient(parameters, observation, episode.actions[t], scale * advantages[i][t],
                                               gradient);
    }
  }
  return gradient;
}

absl::StatusOr<ReinforceLearner> ReinforceLearner::Create(const problem::ProblemSpec& spec,
                                                          const Eigen::Vector3d& weight,
                                                          const ReinforceSettings& settings,
                                                          const policy::MlpPolicy& initial, uint64_t sampling_seed) {
  if (absl::Status s = problem::ValidateProblemSpec(spec); !s.ok()) return s;
  if (absl::Status s = ValidateAdamSettings(settings.adam); !s.ok()) return s;
  if (!(settings.discount >= 0.0 && settings.discount <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("REINFORCE discount = ", metrics::FormatNumber(settings.discount), ": expected a number in [0, 1]"));
  }
  if (!(initial.architecture() == spec.architecture)) {
    return absl::InvalidArgumentError(absl::StrCat("initial policy is ", policy::DescribeArchitecture(initial.architecture()),
                                                   ", expected ", policy::DescribeArchitecture(spec.architecture)));
  }
  absl::StatusOr<policy::ParameterLayout> standard = policy::ParameterLayout::ForArchitecture(spec.architecture);
  if (!standard.ok()) return standard.status();
  if (!(initial.layout() == *standard)) {
    return absl::InvalidArgumentError("initial policy must use SB3's standard parameter layout");
  }
  absl::StatusOr<PolicyGradientNetwork> network = PolicyGradientNetwork::Create(spec.architecture);
  if (!network.ok()) return network.status();
  return ReinforceLearner(spec, weight, settings, *std::move(network), policy::EncodePolicy(initial), sampling_seed);
}

ReinforceLearner::ReinforceLearner(const problem::ProblemSpec& spec, const Eigen::Vector3d& weight,
                                   const ReinforceSettings& settings, PolicyGradientNetwork network,
                                   Eigen::VectorXd parameters, uint64_t sampling_seed)
    : spec_(spec),
      weight_(weight),
      reward_coefficients_(ScalarisedRewardCoefficients(spec, weight)),
      settings_(settings),
      network_(std::move(network)),
      parameters_(std::move(parameters)),
      adam_(parameters_.size(), settings.adam),
      rng_(sampling_seed) {}

absl::StatusOr<ReinforceBatch> ReinforceLearner::Update(highway::Env& env, std::span<const uint64_t> seeds) {
  if (seeds.empty()) return absl::InvalidArgumentError("REINFORCE update: no episode seeds, expected at least one");
  const std::span<const double> parameters(parameters_.data(), static_cast<size_t>(parameters_.size()));
  absl::StatusOr<policy::MlpPolicy> policy = policy::DecodePolicy(spec_.architecture, parameters);
  if (!policy.ok()) return policy.status();
  std::vector<SampledEpisode> batch;
  batch.reserve(seeds.size());
  std::vector<problem::EpisodeOutcome> outcomes;
  ReinforceBatch summary;
  for (uint64_t seed : seeds) {
    absl::StatusOr<SampledEpisode> episode = SampleEpisode(*policy, env, seed, reward_coefficients_, rng_);
    if (!episode.ok()) return episode.status();
    for (double reward : episode->rewards) summary.mean_return += reward;
    outcomes.push_back(episode->outcome);
    batch.push_back(*std::move(episode));
  }
  summary.mean_return /= static_cast<double>(batch.size());
  summary.mean_objectives = problem::ObjectivesFromEpisodes(outcomes, problem::ObjectiveWeights(spec_.scaling, spec_.env));

  const Eigen::VectorXd gradient = ReinforceLossGradient(network_, parameters, batch, settings_.discount);
  adam_.Step(gradient, parameters_);
  // Keep the parameters those of the float32 network that drives and is exported.
  for (double& value : parameters_) value = static_cast<double>(static_cast<float>(value));
  if (!parameters_.allFinite()) {
    return absl::InternalError("REINFORCE update produced a non-finite parameter (learning rate too large?)");
  }
  return summary;
}

}  // namespace neuroaction::baseline
