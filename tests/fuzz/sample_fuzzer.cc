// Fuzz target: a sample file as `neuroaction stats --a FILE --b FILE` reads
// it (one number a line), then the statistics the command prints, with the
// sample compared against itself, against its first half and, split in two,
// its first half against the rest. Only the last can be free of ties, so
// only it reaches the exact p-value (both samples under 50 values, no tie).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/strings/string_view.h"
#include "common/metrics/rank_sum_test.h"
#include "common/metrics/sample_statistics.h"
#include "common/metrics/sample_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<std::vector<double>> sample = metrics::ParseSample(text, "sample.txt");
  if (!sample.ok()) return 0;
  (void)metrics::Median(*sample);
  (void)metrics::InterquartileRange(*sample);
  (void)metrics::WilcoxonRankSumTest(*sample, *sample);
  const std::vector<double> half(sample->begin(), sample->begin() + static_cast<long>((sample->size() + 1) / 2));
  (void)metrics::WilcoxonRankSumTest(*sample, half);
  if (sample->size() < 2) return 0;
  const std::vector<double> rest(sample->begin() + static_cast<long>(half.size()), sample->end());
  (void)metrics::WilcoxonRankSumTest(half, rest);
  return 0;
}
