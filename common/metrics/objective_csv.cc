#include "common/metrics/objective_csv.h"

#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/io/excerpt.h"
#include "common/metrics/number_parse.h"

namespace neuroaction::metrics {
namespace {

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

}  // namespace

absl::StatusOr<PointSet> ParseObjectiveCsv(absl::string_view text, absl::string_view source) {
  const std::string path(source);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark

  std::vector<absl::string_view> lines = absl::StrSplit(text, '\n');
  size_t header_line = 0;
  while (header_line < lines.size() && absl::StripAsciiWhitespace(lines[header_line]).empty()) ++header_line;
  if (header_line == lines.size()) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' is empty; expected a header line with f1, f2, ..."));
  }
  const std::vector<absl::string_view> header = absl::StrSplit(absl::StripAsciiWhitespace(lines[header_line]), ',');
  if (header.size() > kMaxObjectiveCsvColumns) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' header (line ", header_line + 1, ") has ",
                                                   header.size(), " columns: at most ", kMaxObjectiveCsvColumns,
                                                   " are read"));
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
  if (objectives > kMaxObjectiveColumns) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' header has column f", objectives, ": at most f",
                                                   kMaxObjectiveColumns,
                                                   " (exact hypervolume in more dimensions is out of reach)"));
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
    if (static_cast<size_t>(++rows) > kMaxObjectiveRows) {
      return absl::InvalidArgumentError(absl::StrCat("'", path, "' has more than ", kMaxObjectiveRows,
                                                     " data rows (line ", line + 1, "): at most ", kMaxObjectiveRows,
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
  PointSet points(rows, objectives);
  for (int i = 0; i < rows; ++i) {
    for (int k = 0; k < objectives; ++k) points(i, k) = values[static_cast<size_t>(i * objectives + k)];
  }
  return points;
}

}  // namespace neuroaction::metrics
