// `neuroaction hv --ref r1,...,rM FILE.csv`: exact hypervolume of the rows of
// a CSV file. The objectives are the columns named f1..fM (any order, any
// other columns such as x1.. ignored); the value printed is the hypervolume
// of the non-dominated rows, which equals that of all rows because dominated
// points add no volume, so no separate filtering pass is made.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"
#include "common/cli/command_line.h"
#include "common/io/excerpt.h"
#include "common/io/file.h"
#include "common/metrics/hypervolume.h"
#include "common/metrics/number_format.h"
#include "common/metrics/number_parse.h"
#include "common/metrics/objective_csv.h"

namespace neuroaction::cli {
namespace {

constexpr char kUsage[] = "usage: neuroaction hv --ref r1,r2,... FILE.csv";

absl::StatusOr<Eigen::VectorXd> ParseReferencePoint(absl::string_view text) {
  const std::vector<absl::string_view> parts = absl::StrSplit(text, ',');
  Eigen::VectorXd reference(static_cast<Eigen::Index>(parts.size()));
  for (size_t k = 0; k < parts.size(); ++k) {
    if (!metrics::ParseFiniteNumber(parts[k], &reference[static_cast<Eigen::Index>(k)])) {
      return absl::InvalidArgumentError(absl::StrCat("--ref value ", k + 1, " '", io::Excerpt(parts[k]),
                                                     "' is not a finite number (expected --ref r1,r2,...)"));
    }
  }
  return reference;
}

absl::StatusOr<metrics::PointSet> ReadObjectives(const std::string& path) {
  absl::StatusOr<std::string> contents = io::ReadFile(path);
  if (!contents.ok()) return contents.status();
  return metrics::ParseObjectiveCsv(*contents, path);
}

}  // namespace

int RunHvCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) {
    std::fprintf(stderr, "neuroaction hv: expected exactly one CSV file, got %zu arguments\n%s\n", args.size(), kUsage);
    return 2;
  }
  const std::string ref_text = absl::GetFlag(FLAGS_ref);
  if (ref_text.empty()) {
    std::fprintf(stderr, "neuroaction hv: --ref is required\n%s\n", kUsage);
    return 2;
  }
  absl::StatusOr<Eigen::VectorXd> reference = ParseReferencePoint(ref_text);
  if (!reference.ok()) {
    std::fprintf(stderr, "neuroaction hv: %s\n", std::string(reference.status().message()).c_str());
    return 2;
  }
  absl::StatusOr<metrics::PointSet> points = ReadObjectives(args[0]);
  if (!points.ok()) {
    std::fprintf(stderr, "neuroaction hv: %s\n", std::string(points.status().message()).c_str());
    return ExitCode(points.status());
  }
  if (points->cols() != reference->size()) {
    std::fprintf(stderr, "neuroaction hv: --ref has %ld values but '%s' has %ld objective columns (f1..f%ld)\n",
                 static_cast<long>(reference->size()), args[0].c_str(), static_cast<long>(points->cols()),
                 static_cast<long>(points->cols()));
    return 2;
  }
  absl::StatusOr<double> hypervolume = metrics::Hypervolume(*points, *reference);
  if (!hypervolume.ok()) {
    std::fprintf(stderr, "neuroaction hv: '%s': %s\n", args[0].c_str(),
                 std::string(hypervolume.status().message()).c_str());
    return 1;
  }
  std::printf("%s\n", metrics::FormatNumber(*hypervolume).c_str());
  return 0;
}

}  // namespace neuroaction::cli
