// Adam (Kingma & Ba 2015, Algorithm 1) minimising a loss from its gradient,
// in the form torch.optim.Adam computes it (no weight decay, no amsgrad):
//   m = beta1 m + (1 - beta1) g,   v = beta2 v + (1 - beta2) g^2
//   theta -= learning_rate / (1 - beta1^t) * m / (sqrt(v) / sqrt(1 - beta2^t) + epsilon)
#pragma once

#include <cstdint>

#include "Eigen/Core"
#include "absl/status/status.h"

namespace neuroaction::baseline {

struct AdamSettings {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

// InvalidArgument naming the first bad setting: learning_rate and epsilon
// must be finite and > 0, the betas in [0, 1).
absl::Status ValidateAdamSettings(const AdamSettings& settings);

class Adam {
 public:
  // Moments start at zero; `settings` must be valid.
  Adam(int64_t dimension, const AdamSettings& settings);

  // One update of `parameters` (dimension values) against `gradient`.
  void Step(const Eigen::VectorXd& gradient, Eigen::VectorXd& parameters);

  int64_t steps() const { return steps_; }
  const Eigen::VectorXd& first_moment() const { return first_moment_; }
  const Eigen::VectorXd& second_moment() const { return second_moment_; }

 private:
  AdamSettings settings_;
  Eigen::VectorXd first_moment_;
  Eigen::VectorXd second_moment_;
  int64_t steps_ = 0;
};

}  // namespace neuroaction::baseline
