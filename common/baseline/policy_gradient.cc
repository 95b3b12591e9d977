#include "common/baseline/policy_gradient.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/policy/layout.h"

namespace neuroaction::baseline {
namespace {

using RowMajorMap = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using MutableRowMajorMap = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

}  // namespace

double LogSoftmax(const Eigen::VectorXd& logits, int action) {
  const double largest = logits.maxCoeff();
  const double normaliser = std::log((logits.array() - largest).exp().sum());
  return logits[action] - largest - normaliser;
}

absl::StatusOr<PolicyGradientNetwork> PolicyGradientNetwork::Create(const policy::PolicyArchitecture& architecture) {
  absl::StatusOr<policy::ParameterLayout> layout = policy::ParameterLayout::ForArchitecture(architecture);
  if (!layout.ok()) return layout.status();
  std::vector<LayerSlots> layers;
  int inputs = architecture.observation_size;
  auto add_layer = [&](const std::string& weight_name, const std::string& bias_name, int outputs) {
    // ForArchitecture produced both names, so Find cannot fail here.
    layers.push_back({inputs, outputs, layout->Find(weight_name)->start, layout->Find(bias_name)->start});
    inputs = outputs;
  };
  for (size_t i = 0; i < architecture.hidden_sizes.size(); ++i) {
    add_layer(policy::HiddenWeightName(static_cast<int>(i)), policy::HiddenBiasName(static_cast<int>(i)),
              architecture.hidden_sizes[i]);
  }
  add_layer(std::string(policy::kActionWeightName), std::string(policy::kActionBiasName), architecture.action_count);
  return PolicyGradientNetwork(architecture, std::move(layers), layout->dimension());
}

PolicyGradientNetwork::ForwardPass PolicyGradientNetwork::Forward(std::span<const double> parameters,
                                                                  std::span<const float> observation) const {
  ForwardPass pass;
  pass.pre_activations.reserve(layers_.size());
  pass.activations.reserve(layers_.size());
  pass.activations.push_back(
      Eigen::Map<const Eigen::VectorXf>(observation.data(), static_cast<Eigen::Index>(observation.size()))
          .cast<double>());
  for (size_t l = 0; l < layers_.size(); ++l) {
    const LayerSlots& slots = layers_[l];
    const RowMajorMap weight(parameters.data() + slots.weight_start, slots.outputs, slots.inputs);
    const Eigen::Map<const Eigen::VectorXd> bias(parameters.data() + slots.bias_start, slots.outputs);
    pass.pre_activations.push_back(weight * pass.activations.back() + bias);
    if (l + 1 == layers_.size()) break;
    Eigen::VectorXd activation = pass.pre_activations.back();
    if (architecture_.activation == policy::Activation::kTanh) {
      for (double& value : activation) value = std::tanh(value);
    } else {
      for (double& value : activation) value = std::max(value, 0.0);
    }
    pass.activations.push_back(std::move(activation));
  }
  return pass;
}

Eigen::VectorXd PolicyGradientNetwork::Logits(std::span<const double> parameters,
                                              std::span<const float> observation) const {
  return Forward(parameters, observation).pre_activations.back();
}

double PolicyGradientNetwork::LogProbability(std::span<const double> parameters, std::span<const float> observation,
                                             int action) const {
  return LogSoftmax(Logits(parameters, observation), action);
}

double PolicyGradientNetwork::AccumulateLogProbabilityGradient(std::span<const double> parameters,
                                                               std::span<const float> observation, int action,
                                                               double coefficient, Eigen::VectorXd& gradient) const {
  const ForwardPass pass = Forward(parameters, observation);
  const Eigen::VectorXd& logits = pass.pre_activations.back();
  const double log_probability = LogSoftmax(logits, action);
  // d log softmax(z)[a] / dz = onehot(a) - softmax(z).
  Eigen::VectorXd probabilities = (logits.array() - logits.maxCoeff()).exp().matrix();
  probabilities /= probabilities.sum();
  Eigen::VectorXd delta = -coefficient * probabilities;
  delta[action] += coefficient;
  for (size_t l = layers_.size(); l-- > 0;) {
    const LayerSlots& slots = layers_[l];
    MutableRowMajorMap weight_gradient(gradient.data() + slots.weight_start, slots.outputs, slots.inputs);
    Eigen::Map<Eigen::VectorXd> bias_gradient(gradient.data() + slots.bias_start, slots.outputs);
    weight_gradient.noalias() += delta * pass.activations[l].transpose();
    bias_gradient += delta;
    if (l == 0) break;
    const RowMajorMap weight(parameters.data() + slots.weight_start, slots.outputs, slots.inputs);
    Eigen::VectorXd upstream = weight.transpose() * delta;
    // Through layer l-1's activation: tanh' = 1 - a^2, relu' = [z > 0].
    if (architecture_.activation == policy::Activation::kTanh) {
      upstream.array() *= 1.0 - pass.activations[l].array().square();
    } else {
      upstream.array() *= (pass.pre_activations[l - 1].array() > 0.0).cast<double>();
    }
    delta = std::move(upstream);
  }
  return log_probability;
}

}  // namespace neuroaction::baseline
