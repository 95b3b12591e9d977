#include "common/baseline/adam.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/metrics/number_format.h"

namespace neuroaction::baseline {

absl::Status ValidateAdamSettings(const AdamSettings& settings) {
  auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  auto beta = [](double value) { return value >= 0.0 && value < 1.0; };
  if (!positive(settings.learning_rate)) {
    return absl::InvalidArgumentError(absl::StrCat("Adam learning_rate = ", metrics::FormatNumber(settings.learning_rate),
                                                   ": expected a finite number > 0"));
  }
  if (!beta(settings.beta1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("Adam beta1 = ", metrics::FormatNumber(settings.beta1), ": expected a number in [0, 1)"));
  }
  if (!beta(settings.beta2)) {
    return absl::InvalidArgumentError(
        absl::StrCat("Adam beta2 = ", metrics::FormatNumber(settings.beta2), ": expected a number in [0, 1)"));
  }
  if (!positive(settings.epsilon)) {
    return absl::InvalidArgumentError(
        absl::StrCat("Adam epsilon = ", metrics::FormatNumber(settings.epsilon), ": expected a finite number > 0"));
  }
  return absl::OkStatus();
}

Adam::Adam(int64_t dimension, const AdamSettings& settings)
    : settings_(settings),
      first_moment_(Eigen::VectorXd::Zero(dimension)),
      second_moment_(Eigen::VectorXd::Zero(dimension)) {}

void Adam::Step(const Eigen::VectorXd& gradient, Eigen::VectorXd& parameters) {
  ++steps_;
  const double t = static_cast<double>(steps_);
  first_moment_ = settings_.beta1 * first_moment_ + (1.0 - settings_.beta1) * gradient;
  second_moment_ = settings_.beta2 * second_moment_ + (1.0 - settings_.beta2) * gradient.cwiseProduct(gradient);
  const double step_size = settings_.learning_rate / (1.0 - std::pow(settings_.beta1, t));
  const double second_correction = std::sqrt(1.0 - std::pow(settings_.beta2, t));
  parameters.array() -=
      step_size * first_moment_.array() / (second_moment_.array().sqrt() / second_correction + settings_.epsilon);
}

}  // namespace neuroaction::baseline
