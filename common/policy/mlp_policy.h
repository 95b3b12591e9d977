// The evolved driving policy: SB3 A2C MlpPolicy's actor on Eigen.
//   logits = action_net(act(policy_net.2(act(policy_net.0(flatten(obs))))))
// Arithmetic is float32, as in PyTorch (SB3 policies are float32 and
// highway-env's Kinematics observations are float32), so logits agree with
// SB3's to float32 rounding. They are not bit-identical: PyTorch's GEMM
// accumulates in a different order and uses its own vectorised tanh, while
// this class uses Eigen's matrix-vector product and std::tanh.
// An MlpPolicy is immutable after construction except through MutableTensor,
// and all const methods are safe to call from several threads.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/policy/architecture.h"
#include "common/policy/layout.h"

namespace neuroaction::policy {

class MlpPolicy {
 public:
  // Row-major so that a weight's storage is PyTorch's [out, in] layout.
  using WeightMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  struct DenseLayer {
    WeightMatrix weight;  // [out, in]
    Eigen::VectorXf bias;  // [out]
  };

  // All weights and biases zero; the layout is SB3's standard one.
  static absl::StatusOr<MlpPolicy> Zeros(const PolicyArchitecture& architecture);
  // All zero, with a custom layout (which must describe `architecture`); the
  // policy then encodes to and decodes from that layout.
  static absl::StatusOr<MlpPolicy> Zeros(const PolicyArchitecture& architecture,
                                         ParameterLayout layout);

  const PolicyArchitecture& architecture() const { return architecture_; }
  // The table that travels with this policy: it is what EncodePolicy writes
  // and what the safetensors export stores.
  const ParameterLayout& layout() const { return layout_; }
  int64_t parameter_count() const { return layout_.dimension(); }

  // Hidden layers in order, then action_net.
  const std::vector<DenseLayer>& layers() const { return layers_; }

  // A named tensor's values in PyTorch row-major order. NotFound for a name
  // the architecture does not have.
  absl::StatusOr<std::span<const float>> Tensor(std::string_view name) const;
  absl::StatusOr<std::span<float>> MutableTensor(std::string_view name);

  // Logits for one observation: observation_size floats, row-major (highway-
  // env's 5x5 Kinematics array flattened as numpy/nn.Flatten do).
  absl::StatusOr<Eigen::VectorXf> Logits(std::span<const float> observation) const;

  // Deterministic action, SB3's predict(obs, deterministic=True): the argmax
  // of the float32 softmax probabilities, lowest index on ties
  // (DeterministicAction in action_selection.h).
  absl::StatusOr<int> Act(std::span<const float> observation) const;

  // Stochastic action: one draw from softmax(logits) using `rng`
  // (SB3's predict(obs, deterministic=False), with our own generator).
  absl::StatusOr<int> SampleAction(std::span<const float> observation,
                                   std::mt19937_64& rng) const;

 private:
  MlpPolicy(PolicyArchitecture architecture, ParameterLayout layout,
            std::vector<DenseLayer> layers)
      : architecture_(std::move(architecture)),
        layout_(std::move(layout)),
        layers_(std::move(layers)) {}

  // Which layer holds `name`, and whether it is that layer's bias.
  struct TensorLocation {
    size_t layer;
    bool is_bias;
  };
  absl::StatusOr<TensorLocation> Locate(std::string_view name) const;

  PolicyArchitecture architecture_;
  ParameterLayout layout_;
  std::vector<DenseLayer> layers_;
};

}  // namespace neuroaction::policy
