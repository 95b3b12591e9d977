// The score function of the policy network for REINFORCE: log pi(a | s) of
// the softmax policy over the logits of policy::MlpPolicy's network, and its
// gradient by backpropagation, both in double precision.
//
// Parameters are a decision vector in SB3's standard layout
// (policy::ParameterLayout::ForArchitecture), the same vector EncodePolicy
// writes, so a gradient step moves exactly the numbers that are exported.
// The forward pass is the network of mlp_policy.h computed in double:
//   a_0 = observation, z_l = W_l a_{l-1} + b_l, a_l = act(z_l), logits = z_L.
// ReLU's derivative at 0 is taken as 0 (PyTorch's convention).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/policy/architecture.h"

namespace neuroaction::baseline {

class PolicyGradientNetwork {
 public:
  // The architecture must be valid (policy::ValidateArchitecture).
  static absl::StatusOr<PolicyGradientNetwork> Create(const policy::PolicyArchitecture& architecture);

  const policy::PolicyArchitecture& architecture() const { return architecture_; }
  // D, the decision-vector length.
  int64_t parameter_count() const { return parameter_count_; }

  // Logits in double. `parameters` has parameter_count() values,
  // `observation` architecture().observation_size.
  Eigen::VectorXd Logits(std::span<const double> parameters, std::span<const float> observation) const;

  // log softmax(logits)[action], computed after subtracting the largest logit.
  double LogProbability(std::span<const double> parameters, std::span<const float> observation, int action) const;

  // gradient += coefficient * d log pi(action | observation) / d parameters,
  // gradient in the parameters' layout. Returns log pi(action | observation).
  double AccumulateLogProbabilityGradient(std::span<const double> parameters, std::span<const float> observation,
                                          int action, double coefficient, Eigen::VectorXd& gradient) const;

 private:
  // One dense layer's place in the decision vector (row-major [out, in]).
  struct LayerSlots {
    int inputs = 0;
    int outputs = 0;
    int64_t weight_start = 0;
    int64_t bias_start = 0;
  };

  PolicyGradientNetwork(policy::PolicyArchitecture architecture, std::vector<LayerSlots> layers,
                        int64_t parameter_count)
      : architecture_(std::move(architecture)), layers_(std::move(layers)), parameter_count_(parameter_count) {}

  // Pre-activations z_l of every layer (the last is the logits) and
  // activations a_l (a_0 = observation) of one forward pass.
  struct ForwardPass {
    std::vector<Eigen::VectorXd> pre_activations;
    std::vector<Eigen::VectorXd> activations;
  };
  ForwardPass Forward(std::span<const double> parameters, std::span<const float> observation) const;

  policy::PolicyArchitecture architecture_;
  std::vector<LayerSlots> layers_;  // hidden layers in order, then action_net
  int64_t parameter_count_ = 0;
};

// log softmax(logits)[action] with the largest logit subtracted first.
double LogSoftmax(const Eigen::VectorXd& logits, int action);

}  // namespace neuroaction::baseline
