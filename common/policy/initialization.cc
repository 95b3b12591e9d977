#include "common/policy/initialization.h"

#include <utility>

#include "Eigen/QR"
#include "absl/strings/str_cat.h"
#include "common/policy/encoding.h"
#include "common/random/portable_random.h"

namespace neuroaction::policy {

Eigen::MatrixXd OrthogonalMatrix(int rows, int cols, double gain, std::mt19937_64& rng) {
  // Filled row-major, as torch's normal_ fills a contiguous [rows, cols] tensor.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> gaussian(rows, cols);
  double* data = gaussian.data();
  const Eigen::Index count = gaussian.size();
  for (Eigen::Index i = 0; i < count; i += 2) {
    const random::NormalPair pair = random::StandardNormalPair(rng);
    data[i] = pair.first;
    if (i + 1 < count) data[i + 1] = pair.second;
  }
  const bool wide = rows < cols;
  const Eigen::MatrixXd tall = wide ? Eigen::MatrixXd(gaussian.transpose()) : Eigen::MatrixXd(gaussian);

  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(tall);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall.rows(), tall.cols());
  const Eigen::VectorXd r_diagonal = qr.matrixQR().diagonal();
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    // torch uses sign(), which is 0 for a zero pivot; a zero pivot has
    // probability zero for a Gaussian matrix, and keeping the column is safer.
    if (r_diagonal[j] < 0.0) q.col(j) = -q.col(j);
  }
  if (wide) q.transposeInPlace();
  return gain * q;
}

absl::StatusOr<MlpPolicy> InitialPolicy(const PolicyArchitecture& architecture,
                                        std::mt19937_64& rng) {
  absl::StatusOr<MlpPolicy> policy = MlpPolicy::Zeros(architecture);
  if (!policy.ok()) return policy.status();
  const size_t layer_count = policy->layers().size();
  for (size_t i = 0; i < layer_count; ++i) {
    const MlpPolicy::DenseLayer& layer = policy->layers()[i];
    const bool is_action_layer = i + 1 == layer_count;
    const Eigen::MatrixXd weight =
        OrthogonalMatrix(static_cast<int>(layer.weight.rows()), static_cast<int>(layer.weight.cols()),
                         is_action_layer ? kActionLayerGain : kHiddenLayerGain, rng);
    const std::string name = is_action_layer ? std::string(kActionWeightName)
                                             : HiddenWeightName(static_cast<int>(i));
    std::span<float> tensor = *policy->MutableTensor(name);
    // Row-major, matching the tensor's storage.
    for (Eigen::Index r = 0; r < weight.rows(); ++r) {
      for (Eigen::Index c = 0; c < weight.cols(); ++c) {
        tensor[r * weight.cols() + c] = static_cast<float>(weight(r, c));
      }
    }
  }
  return policy;
}

absl::StatusOr<MlpPolicy> InitialPolicy(const PolicyArchitecture& architecture, uint64_t seed) {
  std::mt19937_64 rng(seed);
  return InitialPolicy(architecture, rng);
}

absl::StatusOr<Eigen::VectorXd> InitialDecisionVector(const PolicyArchitecture& architecture,
                                                      const DecisionBounds& bounds,
                                                      std::mt19937_64& rng) {
  if (absl::Status status = ValidateArchitecture(architecture); !status.ok()) return status;
  if (absl::Status status = ValidateBounds(bounds, ParameterCount(architecture)); !status.ok()) {
    return status;
  }
  absl::StatusOr<MlpPolicy> policy = InitialPolicy(architecture, rng);
  if (!policy.ok()) return policy.status();
  return ClipToBounds(EncodePolicy(*policy), bounds);
}

absl::StatusOr<Eigen::MatrixXd> InitialPopulation(const PolicyArchitecture& architecture,
                                                  const DecisionBounds& bounds, int count,
                                                  std::mt19937_64& rng) {
  if (count < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("population size is ", count, "; expected a non-negative count"));
  }
  if (absl::Status status = ValidateArchitecture(architecture); !status.ok()) return status;
  Eigen::MatrixXd population(count, ParameterCount(architecture));
  for (int i = 0; i < count; ++i) {
    absl::StatusOr<Eigen::VectorXd> individual = InitialDecisionVector(architecture, bounds, rng);
    if (!individual.ok()) return individual.status();
    population.row(i) = individual->transpose();
  }
  return population;
}

}  // namespace neuroaction::policy
