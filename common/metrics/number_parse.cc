#include "common/metrics/number_parse.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "absl/strings/ascii.h"

namespace neuroaction::metrics {

bool ParseFiniteNumber(absl::string_view text, double* value) {
  text = absl::StripAsciiWhitespace(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const std::from_chars_result result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(*value);
}

}  // namespace neuroaction::metrics
