#include "common/policy/action_selection.h"

#include <array>
#include <cmath>
#include <vector>

#include "common/random/portable_random.h"

namespace neuroaction::policy {

int ArgmaxAction(std::span<const float> logits) {
  int best = 0;
  for (int i = 0; i < static_cast<int>(logits.size()); ++i) {
    if (std::isnan(logits[i])) return i;
    if (logits[i] > logits[best]) best = i;
  }
  return best;
}

namespace {

// torch.sum over one contiguous row of floats (aten's row_sum with
// ilp_factor 4, for rows below the 64 elements where its cascade begins):
// partial sums over the indices i mod 4, the tail i >= 4 * floor(n / 4)
// added to the first, then partial sums 1, 2, 3 added to it in order.
float TorchRowSum(std::span<const float> values) {
  const size_t n = values.size();
  const size_t rows = n / 4;
  std::array<float, 4> partial = {0.0f, 0.0f, 0.0f, 0.0f};
  for (size_t row = 0; row < rows; ++row) {
    for (size_t k = 0; k < 4; ++k) partial[k] += values[4 * row + k];
  }
  for (size_t i = 4 * rows; i < n; ++i) partial[0] += values[i];
  for (size_t k = 1; k < 4; ++k) partial[0] += partial[k];
  return partial[0];
}

// The row's maximum as torch.amax / vec::maximum: NaN propagates.
float TorchMax(std::span<const float> values) {
  float largest = values[0];
  for (float value : values) {
    if (std::isnan(value)) return value;
    if (value > largest) largest = value;
  }
  return largest;
}

}  // namespace

void CategoricalProbabilities(std::span<const float> logits, std::span<float> probabilities) {
  const size_t n = logits.size();
  // Categorical.__init__: logits - logits.logsumexp(dim=-1, keepdim=True).
  const float largest = TorchMax(logits);
  for (size_t i = 0; i < n; ++i) probabilities[i] = std::exp(logits[i] - largest);
  const float shift = std::isinf(largest) ? 0.0f : largest;
  const float log_sum_exp = std::log(TorchRowSum(probabilities)) + shift;
  // F.softmax of the normalised logits (aten's _vec_softmax_lastdim).
  for (size_t i = 0; i < n; ++i) probabilities[i] = logits[i] - log_sum_exp;
  const float normalised_largest = TorchMax(probabilities);
  float total = 0.0f;
  for (size_t i = 0; i < n; ++i) {
    probabilities[i] = std::exp(probabilities[i] - normalised_largest);
    total += probabilities[i];
  }
  const float reciprocal = 1.0f / total;
  for (size_t i = 0; i < n; ++i) probabilities[i] *= reciprocal;
}

int DeterministicAction(std::span<const float> logits) {
  // Policies have a handful of actions; only unusually wide ones allocate.
  constexpr size_t kInline = 16;
  if (logits.size() > kInline) {
    std::vector<float> probabilities(logits.size());
    CategoricalProbabilities(logits, probabilities);
    return ArgmaxAction(probabilities);
  }
  std::array<float, kInline> buffer;
  const std::span<float> probabilities(buffer.data(), logits.size());
  CategoricalProbabilities(logits, probabilities);
  return ArgmaxAction(probabilities);
}

int SampleSoftmaxAction(std::span<const float> logits, std::mt19937_64& rng) {
  const double u = random::UniformUnit(rng);
  const int best = ArgmaxAction(logits);
  const double largest = logits[best];
  if (!std::isfinite(largest)) return best;

  std::vector<double> cumulative(logits.size());
  double total = 0.0;
  for (size_t i = 0; i < logits.size(); ++i) {
    total += std::exp(static_cast<double>(logits[i]) - largest);
    cumulative[i] = total;
  }
  const double threshold = u * total;
  for (size_t i = 0; i < logits.size(); ++i) {
    if (threshold < cumulative[i]) return static_cast<int>(i);
  }
  // Only reachable if rounding makes u * total == total: take the last action
  // with a non-zero probability.
  for (size_t i = logits.size(); i-- > 0;) {
    if (cumulative[i] > (i == 0 ? 0.0 : cumulative[i - 1])) return static_cast<int>(i);
  }
  return best;
}

}  // namespace neuroaction::policy
