// `neuroaction stats --a FILE --b FILE`: compares two samples of an
// indicator (one number a line in each file; blank lines ignored). Prints,
// one number a line in shortest round-trip form, in this order:
//   median(A), IQR(A), median(B), IQR(B), two-sided Wilcoxon rank-sum p
// with R's definitions (median(), IQR() = type-7 quartiles, wilcox.test()).
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"
#include "common/cli/command_line.h"
#include "common/io/file.h"
#include "common/metrics/number_format.h"
#include "common/metrics/rank_sum_test.h"
#include "common/metrics/sample_text.h"
#include "common/metrics/sample_statistics.h"

namespace neuroaction::cli {
namespace {

constexpr char kUsage[] = "usage: neuroaction stats --a FILE --b FILE";

absl::StatusOr<std::vector<double>> ReadSample(const std::string& path) {
  absl::StatusOr<std::string> contents = io::ReadFile(path);
  if (!contents.ok()) return contents.status();
  return metrics::ParseSample(*contents, path);
}

}  // namespace

int RunStatsCommand(const std::vector<std::string>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "neuroaction stats: unexpected argument '%s'\n%s\n", args[0].c_str(), kUsage);
    return 2;
  }
  const std::string path_a = absl::GetFlag(FLAGS_a);
  const std::string path_b = absl::GetFlag(FLAGS_b);
  if (path_a.empty() || path_b.empty()) {
    std::fprintf(stderr, "neuroaction stats: both --a and --b are required\n%s\n", kUsage);
    return 2;
  }
  absl::StatusOr<std::vector<double>> a = ReadSample(path_a);
  if (!a.ok()) {
    std::fprintf(stderr, "neuroaction stats: %s\n", std::string(a.status().message()).c_str());
    return ExitCode(a.status());
  }
  absl::StatusOr<std::vector<double>> b = ReadSample(path_b);
  if (!b.ok()) {
    std::fprintf(stderr, "neuroaction stats: %s\n", std::string(b.status().message()).c_str());
    return ExitCode(b.status());
  }
  const absl::StatusOr<double> median_a = metrics::Median(*a);
  const absl::StatusOr<double> iqr_a = metrics::InterquartileRange(*a);
  const absl::StatusOr<double> median_b = metrics::Median(*b);
  const absl::StatusOr<double> iqr_b = metrics::InterquartileRange(*b);
  const absl::StatusOr<metrics::RankSumTestResult> test = metrics::WilcoxonRankSumTest(*a, *b);
  for (const absl::Status& status :
       {median_a.status(), iqr_a.status(), median_b.status(), iqr_b.status(), test.status()}) {
    if (!status.ok()) {
      std::fprintf(stderr, "neuroaction stats: %s\n", std::string(status.message()).c_str());
      return 1;
    }
  }
  for (double value : {*median_a, *iqr_a, *median_b, *iqr_b, test->p_value}) {
    std::printf("%s\n", metrics::FormatNumber(value).c_str());
  }
  return 0;
}

}  // namespace neuroaction::cli
