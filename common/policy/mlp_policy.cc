#include "common/policy/mlp_policy.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/policy/action_selection.h"

namespace neuroaction::policy {

absl::StatusOr<MlpPolicy> MlpPolicy::Zeros(const PolicyArchitecture& architecture) {
  absl::StatusOr<ParameterLayout> layout = ParameterLayout::ForArchitecture(architecture);
  if (!layout.ok()) return layout.status();
  return Zeros(architecture, *std::move(layout));
}

absl::StatusOr<MlpPolicy> MlpPolicy::Zeros(const PolicyArchitecture& architecture,
                                           ParameterLayout layout) {
  if (absl::Status status = layout.CheckDescribes(architecture); !status.ok()) return status;
  std::vector<DenseLayer> layers;
  int inputs = architecture.observation_size;
  for (int width : architecture.hidden_sizes) {
    layers.push_back({WeightMatrix::Zero(width, inputs), Eigen::VectorXf::Zero(width)});
    inputs = width;
  }
  layers.push_back({WeightMatrix::Zero(architecture.action_count, inputs),
                    Eigen::VectorXf::Zero(architecture.action_count)});
  return MlpPolicy(architecture, std::move(layout), std::move(layers));
}

absl::StatusOr<MlpPolicy::TensorLocation> MlpPolicy::Locate(std::string_view name) const {
  const size_t hidden = architecture_.hidden_sizes.size();
  if (name == kActionWeightName) return TensorLocation{hidden, false};
  if (name == kActionBiasName) return TensorLocation{hidden, true};
  for (size_t i = 0; i < hidden; ++i) {
    if (name == HiddenWeightName(static_cast<int>(i))) return TensorLocation{i, false};
    if (name == HiddenBiasName(static_cast<int>(i))) return TensorLocation{i, true};
  }
  return absl::NotFoundError(absl::StrCat("policy ", DescribeArchitecture(architecture_),
                                          " has no tensor named '", std::string(name), "'"));
}

absl::StatusOr<std::span<const float>> MlpPolicy::Tensor(std::string_view name) const {
  absl::StatusOr<TensorLocation> location = Locate(name);
  if (!location.ok()) return location.status();
  const DenseLayer& layer = layers_[location->layer];
  if (location->is_bias) {
    return std::span<const float>(layer.bias.data(), static_cast<size_t>(layer.bias.size()));
  }
  return std::span<const float>(layer.weight.data(), static_cast<size_t>(layer.weight.size()));
}

absl::StatusOr<std::span<float>> MlpPolicy::MutableTensor(std::string_view name) {
  absl::StatusOr<TensorLocation> location = Locate(name);
  if (!location.ok()) return location.status();
  DenseLayer& layer = layers_[location->layer];
  if (location->is_bias) {
    return std::span<float>(layer.bias.data(), static_cast<size_t>(layer.bias.size()));
  }
  return std::span<float>(layer.weight.data(), static_cast<size_t>(layer.weight.size()));
}

absl::StatusOr<Eigen::VectorXf> MlpPolicy::Logits(std::span<const float> observation) const {
  if (static_cast<int64_t>(observation.size()) != architecture_.observation_size) {
    return absl::InvalidArgumentError(absl::StrCat(
        "observation has ", observation.size(), " values; policy ",
        DescribeArchitecture(architecture_), " expects ", architecture_.observation_size));
  }
  Eigen::VectorXf activations =
      Eigen::Map<const Eigen::VectorXf>(observation.data(), architecture_.observation_size);
  const size_t hidden = architecture_.hidden_sizes.size();
  for (size_t i = 0; i < hidden; ++i) {
    Eigen::VectorXf next = layers_[i].weight * activations + layers_[i].bias;
    // std::tanh rather than Eigen's array tanh: Eigen's float tanh is a fast
    // rational approximation, libm's is within an ulp of the true value.
    if (architecture_.activation == Activation::kTanh) {
      for (float& value : next) value = std::tanh(value);
    } else {
      for (float& value : next) value = std::max(value, 0.0f);
    }
    activations.swap(next);
  }
  return Eigen::VectorXf(layers_[hidden].weight * activations + layers_[hidden].bias);
}

absl::StatusOr<int> MlpPolicy::Act(std::span<const float> observation) const {
  absl::StatusOr<Eigen::VectorXf> logits = Logits(observation);
  if (!logits.ok()) return logits.status();
  return DeterministicAction(std::span<const float>(logits->data(), static_cast<size_t>(logits->size())));
}

absl::StatusOr<int> MlpPolicy::SampleAction(std::span<const float> observation,
                                            std::mt19937_64& rng) const {
  absl::StatusOr<Eigen::VectorXf> logits = Logits(observation);
  if (!logits.ok()) return logits.status();
  return SampleSoftmaxAction(
      std::span<const float>(logits->data(), static_cast<size_t>(logits->size())), rng);
}

}  // namespace neuroaction::policy
