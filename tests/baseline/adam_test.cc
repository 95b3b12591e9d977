#include "common/baseline/adam.h"

#include <cmath>

#include "gtest/gtest.h"

namespace neuroaction::baseline {
namespace {

// Two steps worked by hand from Kingma & Ba's Algorithm 1 with
// lr = 0.1, beta1 = 0.9, beta2 = 0.999, eps = 1e-8, theta_0 = (1, -2),
// g_1 = (0.5, -4), g_2 = (-1, 2):
//   step 1: m = (0.05, -0.4), v = (0.00025, 0.016); m_hat = g_1, v_hat = g_1^2,
//           theta_1 = theta_0 - 0.1 * g_1 / (|g_1| + eps) = (0.9, -1.9) (to eps).
//   step 2: m = (-0.055, -0.16), v = (0.00124975, 0.019984);
//           m_hat = m / 0.19, v_hat = v / 0.001999,
//           theta_2 = theta_1 - 0.1 * m_hat / (sqrt(v_hat) + eps).
TEST(Adam, TwoStepsMatchTheHandComputedUpdate) {
  AdamSettings settings;
  settings.learning_rate = 0.1;
  Adam adam(2, settings);
  Eigen::VectorXd theta = (Eigen::VectorXd(2) << 1.0, -2.0).finished();

  adam.Step((Eigen::VectorXd(2) << 0.5, -4.0).finished(), theta);
  EXPECT_NEAR(theta[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
  EXPECT_NEAR(theta[1], -2.0 + 0.1 * 4.0 / (4.0 + 1e-8), 1e-15);
  EXPECT_NEAR(adam.first_moment()[1], -0.4, 1e-15);
  EXPECT_NEAR(adam.second_moment()[1], 0.016, 1e-15);

  adam.Step((Eigen::VectorXd(2) << -1.0, 2.0).finished(), theta);
  const double m_hat[2] = {-0.055 / 0.19, -0.16 / 0.19};
  const double v_hat[2] = {0.00124975 / 0.001999, 0.019984 / 0.001999};
  const double theta_1[2] = {1.0 - 0.1 * 0.5 / (0.5 + 1e-8), -2.0 + 0.1 * 4.0 / (4.0 + 1e-8)};
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(theta[i], theta_1[i] - 0.1 * m_hat[i] / (std::sqrt(v_hat[i]) + 1e-8), 1e-12) << i;
  }
  EXPECT_EQ(adam.steps(), 2);
}

// Minimises a badly scaled quadratic 0.5 * sum(a_i x_i^2): Adam's per-
// coordinate scaling reaches the minimum in every coordinate alike.
TEST(Adam, MinimisesABadlyScaledQuadratic) {
  AdamSettings settings;
  settings.learning_rate = 0.05;
  const Eigen::Vector3d curvature(1e-3, 1.0, 1e3);
  Adam adam(3, settings);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 1.0);
  for (int step = 0; step < 2000; ++step) adam.Step(curvature.cwiseProduct(x), x);
  EXPECT_LT(x.cwiseAbs().maxCoeff(), 1e-2);
}

TEST(Adam, RejectsBadSettings) {
  AdamSettings settings;
  settings.learning_rate = 0.0;
  EXPECT_EQ(ValidateAdamSettings(settings).message(), "Adam learning_rate = 0: expected a finite number > 0");
  settings = AdamSettings{};
  settings.beta2 = 1.0;
  EXPECT_EQ(ValidateAdamSettings(settings).message(), "Adam beta2 = 1: expected a number in [0, 1)");
  EXPECT_TRUE(ValidateAdamSettings(AdamSettings{}).ok());
}

}  // namespace
}  // namespace neuroaction::baseline
