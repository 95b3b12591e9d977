#include "common/metrics/sample_text.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/io/excerpt.h"
#include "common/metrics/number_parse.h"

namespace neuroaction::metrics {

absl::StatusOr<std::vector<double>> ParseSample(absl::string_view text, absl::string_view source) {
  const std::string path(source);
  std::vector<double> sample;
  const std::vector<absl::string_view> lines = absl::StrSplit(text, '\n');
  for (size_t line = 0; line < lines.size(); ++line) {
    const absl::string_view number = absl::StripAsciiWhitespace(lines[line]);
    if (number.empty()) continue;
    double value = 0.0;
    if (!ParseFiniteNumber(number, &value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", path, "' line ", line + 1, ": '", io::Excerpt(number), "' is not a finite number"));
    }
    if (sample.size() == kMaxSampleSize) {
      return absl::InvalidArgumentError(absl::StrCat("'", path, "' line ", line + 1, ": more than ", kMaxSampleSize,
                                                     " numbers; at most ", kMaxSampleSize, " are read"));
    }
    sample.push_back(value);
  }
  if (sample.empty()) return absl::InvalidArgumentError(absl::StrCat("'", path, "' holds no numbers"));
  return sample;
}

}  // namespace neuroaction::metrics
