// `neuroaction hv --ref r1,...,rM FILE.csv`: exact hypervolume of the rows of
// a CSV file. The objectives are the columns named f1..fM (any order, any
// other columns such as x1.. ignored); the value printed is the hypervolume
// of the non-dominated rows, which equals that of all rows because dominated
// points add no volume, so no separate filtering pass is made.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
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

namespace neuroaction::cli {
namespace {

constexpr char kUsage[] = "usage: neuroaction hv --ref r1,r2,... FILE.csv";

// Bounds on the CSV (besides the file reader's 64 MiB): exact hypervolume
// in more dimensions, or of more points, is not a computation that ends.
constexpr size_t kMaxRows = 1'000'000;
constexpr size_t kMaxColumns = 1'000'000;
constexpr int kMaxObjectives = 32;

// Whole-string finite number; std::from_chars so that the locale never
// changes the decimal separator.
bool ParseFiniteNumber(absl::string_view text, double* value) {
  text = absl::StripAsciiWhitespace(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const std::from_chars_result result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(*value);
}

absl::StatusOr<Eigen::VectorXd> ParseReferencePoint(absl::string_view text) {
  const std::vector<absl::string_view> parts = absl::StrSplit(text, ',');
  Eigen::VectorXd reference(static_cast<Eigen::Index>(parts.size()));
  for (size_t k = 0; k < parts.size(); ++k) {
    if (!ParseFiniteNumber(parts[k], &reference[static_cast<Eigen::Index>(k)])) {
      return absl::InvalidArgumentError(absl::StrCat("--ref value ", k + 1, " '", io::Excerpt(parts[k]),
                                                     "' is not a finite number (expected --ref r1,r2,...)"));
    }
  }
  return reference;
}

// Objective number of a header cell "f<k>" (k >= 1), or 0 for other columns.
int ObjectiveNumber(absl::string_view name) {
  if (name.size() < 2 || name[0] != 'f' || name[1] == '0') return 0;
  int number = 0;
  if (!absl::SimpleAtoi(name.substr(1), &number) || number < 1) return 0;
  for (char c : name.substr(1)) {
    if (!absl::ascii_isdigit(c)) return 0;
  }
  return number;
}

absl::string_view CleanHeaderCell(absl::string_view cell) {
  cell = absl::StripAsciiWhitespace(cell);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
  return cell;
}

absl::StatusOr<metrics::PointSet> ReadObjectives(const std::string& path) {
  absl::StatusOr<std::string> contents = io::ReadFile(path);
  if (!contents.ok()) return contents.status();
  absl::string_view text = *contents;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark

  std::vector<absl::string_view> lines = absl::StrSplit(text, '\n');
  size_t header_line = 0;
  while (header_line < lines.size() && absl::StripAsciiWhitespace(lines[header_line]).empty()) ++header_line;
  if (header_line == lines.size()) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' is empty; expected a header line with f1, f2, ..."));
  }
  const std::vector<absl::string_view> header = absl::StrSplit(absl::StripAsciiWhitespace(lines[header_line]), ',');
  if (header.size() > kMaxColumns) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' header (line ", header_line + 1, ") has ",
                                                   header.size(), " columns: at most ", kMaxColumns, " are read"));
  }
  std::map<int, size_t> objective_columns;  // objective number -> column
  for (size_t column = 0; column < header.size(); ++column) {
    const absl::string_view name = CleanHeaderCell(header[column]);
    const int number = ObjectiveNumber(name);
    if (number == 0) continue;
    if (!objective_columns.emplace(number, column).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", path, "' header names column '", io::Excerpt(name), "' twice"));
    }
  }
  if (objective_columns.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' header '",
                                                   io::Excerpt(absl::StripAsciiWhitespace(lines[header_line])),
                                                   "' has no objective columns; expected f1, f2, ..."));
  }
  const int objectives = objective_columns.rbegin()->first;
  if (objectives > kMaxObjectives) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' header has column f", objectives, ": at most f",
                                                   kMaxObjectives, " (exact hypervolume in more dimensions is out of reach)"));
  }
  for (int k = 1; k <= objectives; ++k) {
    if (!objective_columns.contains(k)) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", path, "' header has column f", objectives, " but no column f", k));
    }
  }

  std::vector<double> values;
  int rows = 0;
  for (size_t line = header_line + 1; line < lines.size(); ++line) {
    const absl::string_view row_text = absl::StripAsciiWhitespace(lines[line]);
    if (row_text.empty()) continue;
    if (static_cast<size_t>(++rows) > kMaxRows) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", path, "' has more than ", kMaxRows, " data rows (line ", line + 1, "): at most ", kMaxRows,
                       " are read"));
    }
    const std::vector<absl::string_view> cells = absl::StrSplit(row_text, ',');
    if (cells.size() != header.size()) {
      return absl::InvalidArgumentError(absl::StrCat("'", path, "' row ", rows, " (line ", line + 1, ") has ",
                                                     cells.size(), " cells but the header has ", header.size()));
    }
    for (int k = 1; k <= objectives; ++k) {
      const absl::string_view cell = cells[objective_columns.at(k)];
      double value = 0.0;
      if (!ParseFiniteNumber(cell, &value)) {
        return absl::InvalidArgumentError(absl::StrCat("'", path, "' row ", rows, " (line ", line + 1, "), column f", k,
                                                       ": '", io::Excerpt(absl::StripAsciiWhitespace(cell)),
                                                       "' is not a finite number"));
      }
      values.push_back(value);
    }
  }
  if (rows == 0) return absl::InvalidArgumentError(absl::StrCat("'", path, "' has a header but no data rows"));
  metrics::PointSet points(rows, objectives);
  for (int i = 0; i < rows; ++i) {
    for (int k = 0; k < objectives; ++k) points(i, k) = values[static_cast<size_t>(i * objectives + k)];
  }
  return points;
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
