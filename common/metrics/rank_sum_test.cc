#include "common/metrics/rank_sum_test.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace neuroaction::metrics {
namespace {

constexpr size_t kExactLimit = 50;  // R: exact when both sizes are below 50

absl::Status ValidateSample(std::span<const double> sample, const char* name) {
  if (sample.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("sample ", name, " is empty; the rank-sum test needs at least one value"));
  }
  for (size_t i = 0; i < sample.size(); ++i) {
    if (std::isnan(sample[i])) {
      return absl::InvalidArgumentError(absl::StrCat("sample ", name, " value ", i, " is NaN; expected a number"));
    }
  }
  return absl::OkStatus();
}

// Number of arrangements giving each value u = 0..m n of the Mann-Whitney
// statistic, from counts(m, n, u) = counts(m - 1, n, u - n) + counts(m, n - 1, u)
// (the largest pooled value belongs to a or to b). Only additions, so
// counts stay exact while they fit in a double's 53 bits.
// One buffer per j, allocated once at its final size (m j + 1) and updated
// in place from counts(i - 1, j, .) to counts(i, j, .): a fresh vector per
// (i, j) allocated sum i j doubles, 12 MB for m = n = 49 (70 ms per test
// under ASan, most of it allocating).
std::vector<double> MannWhitneyCounts(int m, int n) {
  std::vector<std::vector<double>> counts(static_cast<size_t>(n) + 1);  // counts[j]: counts(i, j, .)
  for (int j = 0; j <= n; ++j) {
    counts[static_cast<size_t>(j)].reserve(static_cast<size_t>(m) * static_cast<size_t>(j) + 1);
    counts[static_cast<size_t>(j)] = {1.0};  // i = 0
  }
  for (int i = 1; i <= m; ++i) {
    // counts[0] stays counts(i, 0, .) = {1}; j ascending, so counts[j - 1]
    // already holds row i when row j is updated.
    for (int j = 1; j <= n; ++j) {
      std::vector<double>& current = counts[static_cast<size_t>(j)];  // counts(i - 1, j, .) on entry
      const std::vector<double>& b_is_largest = counts[static_cast<size_t>(j) - 1];  // counts(i, j - 1, .)
      const size_t shift = static_cast<size_t>(j);
      current.resize(static_cast<size_t>(i) * shift + 1, 0.0);
      // u descending: counts(i - 1, j, u - j) is read before it is overwritten.
      for (size_t u = current.size(); u-- > 0;) {
        const double a_is_largest = u >= shift ? current[u - shift] : 0.0;
        current[u] = a_is_largest + (u < b_is_largest.size() ? b_is_largest[u] : 0.0);
      }
    }
  }
  return std::move(counts[static_cast<size_t>(n)]);
}

// P(W <= q) and P(W > q) summed the way R's pwilcox sums them: over the
// lower half of the support, each term divided by the total before adding,
// and complemented as 0.5 - p + 0.5 (R's R_D_Cval), so that p-values agree
// with R's to the last bit wherever the counts are exact.
struct ExactDistribution {
  std::vector<double> counts;
  double total = 0.0;
  double product = 0.0;  // m n

  double SumBelow(int count) const {  // sum of counts[0..count) / total
    double p = 0.0;
    for (int i = 0; i < count; ++i) p += counts[static_cast<size_t>(i)] / total;
    return p;
  }
  static double Complement(double p) { return 0.5 - p + 0.5; }
  double AtMost(double q) const {
    if (q < 0) return 0.0;
    if (q >= product) return 1.0;
    if (q <= product / 2) return SumBelow(static_cast<int>(q) + 1);
    return Complement(SumBelow(static_cast<int>(product - q)));
  }
  double Above(double q) const {
    if (q < 0) return 1.0;
    if (q >= product) return 0.0;
    if (q <= product / 2) return Complement(SumBelow(static_cast<int>(q) + 1));
    return SumBelow(static_cast<int>(product - q));
  }
};

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

absl::StatusOr<RankSumTestResult> WilcoxonRankSumTest(std::span<const double> a, std::span<const double> b) {
  if (absl::Status status = ValidateSample(a, "a"); !status.ok()) return status;
  if (absl::Status status = ValidateSample(b, "b"); !status.ok()) return status;
  const size_t na = a.size();
  const size_t nb = b.size();
  const size_t total = na + nb;

  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::vector<size_t> order(total);
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return pooled[x] < pooled[y]; });

  // Mid-ranks (1-based); tie group sizes feed the variance correction.
  std::vector<double> rank(total);
  double tie_term = 0.0;  // sum of t^3 - t
  bool ties = false;
  for (size_t start = 0; start < total;) {
    size_t end = start + 1;
    while (end < total && pooled[order[end]] == pooled[order[start]]) ++end;
    const double mid_rank = (static_cast<double>(start + 1) + static_cast<double>(end)) / 2.0;
    for (size_t k = start; k < end; ++k) rank[order[k]] = mid_rank;
    const double t = static_cast<double>(end - start);
    if (end - start > 1) ties = true;
    tie_term += t * t * t - t;
    start = end;
  }
  double rank_sum_a = 0.0;
  for (size_t i = 0; i < na; ++i) rank_sum_a += rank[i];

  const double m = static_cast<double>(na);
  const double n = static_cast<double>(nb);
  RankSumTestResult result;
  result.statistic = rank_sum_a - m * (m + 1.0) / 2.0;

  if (na < kExactLimit && nb < kExactLimit && !ties) {
    ExactDistribution distribution;
    distribution.counts = MannWhitneyCounts(static_cast<int>(na), static_cast<int>(nb));
    distribution.total = std::accumulate(distribution.counts.begin(), distribution.counts.end(), 0.0);
    distribution.product = m * n;
    const double w = result.statistic;
    const double one_tail = w > m * n / 2 ? distribution.Above(w - 1.0) : distribution.AtMost(w);
    result.p_value = std::min(1.0, 2.0 * one_tail);
    result.exact = true;
    return result;
  }

  const double centred = result.statistic - m * n / 2.0;
  const double sigma =
      std::sqrt((m * n / 12.0) * ((m + n + 1.0) - tie_term / ((m + n) * (m + n - 1.0))));
  if (!(sigma > 0.0)) {
    result.p_value = 1.0;
    return result;
  }
  const double correction = centred > 0 ? 0.5 : (centred < 0 ? -0.5 : 0.0);
  const double z = (centred - correction) / sigma;
  result.p_value = 2.0 * std::min(NormalCdf(z), NormalCdf(-z));
  return result;
}

}  // namespace neuroaction::metrics
