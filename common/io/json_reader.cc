#include "common/io/json_reader.h"

#include <cstdint>
#include <iterator>
#include <optional>
#include <string_view>
#include <set>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/io/excerpt.h"

namespace neuroaction::io {
namespace {

using nlohmann::json;

// A byte iterator that records the last byte nlohmann's lexer read, so that
// an error raised from a SAX callback (which gets no position) can still
// name its line and column. The lexer reads at most one byte ahead.
class TrackingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator() = default;
  TrackingIterator(const char* at, const char** last_read) : at_(at), last_read_(last_read) {}
  reference operator*() const {
    *last_read_ = at_;
    return *at_;
  }
  TrackingIterator& operator++() {
    ++at_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator before = *this;
    ++at_;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const TrackingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_ = nullptr;
  const char** last_read_ = nullptr;
};

struct Position {
  size_t line = 1;
  size_t column = 1;
};

// nlohmann's convention: lines from 1, columns from 1 counted in bytes.
Position PositionOf(absl::string_view text, size_t offset) {
  Position position;
  const size_t end = std::min(offset, text.size());
  size_t line_start = 0;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++position.line;
      line_start = i + 1;
    }
  }
  position.column = end - line_start + 1;
  return position;
}

// nlohmann's parse_error text without its "[json.exception.parse_error.101]
// parse error at line L, column C: " prefix and with the "last read" token
// (the whole of an unterminated 100 MB string, say) cut to an excerpt.
std::string DescribeSyntaxError(const std::string& what) {
  std::string description = what;
  if (const size_t column = description.find(", column "); column != std::string::npos) {
    if (const size_t colon = description.find(": ", column); colon != std::string::npos) {
      description = description.substr(colon + 2);
    }
  }
  constexpr std::string_view kLastRead = "; last read: '";
  const size_t token_begin = description.find(kLastRead);
  if (token_begin == std::string::npos) return description;
  const size_t token_start = token_begin + kLastRead.size();
  constexpr std::string_view kExpected = "'; expected ";
  size_t token_end = description.rfind(kExpected);
  if (token_end == std::string::npos || token_end < token_start) token_end = description.size() - 1;
  const std::string token = description.substr(token_start, token_end - token_start);
  return absl::StrCat(description.substr(0, token_start), Excerpt(token), description.substr(token_end));
}

// Builds the document (or only checks it) while enforcing the limits.
class BoundedSax {
 public:
  BoundedSax(const JsonLimits& limits, bool build, absl::string_view text, const char* const* last_read)
      : limits_(limits), build_(build), text_(text), last_read_(last_read) {}

  bool null() { return Value(json(nullptr)); }
  bool boolean(bool value) { return Value(json(value)); }
  bool number_integer(json::number_integer_t value) { return Value(json(value), /*number=*/true); }
  bool number_unsigned(json::number_unsigned_t value) { return Value(json(value), /*number=*/true); }
  bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
    return Value(json(value), /*number=*/true);
  }
  bool string(json::string_t& value) {
    after_number_ = false;
    if (value.size() > limits_.max_string_bytes) {
      return Fail(absl::StrCat("a string of ", value.size(), " bytes (\"", Excerpt(value), "\"): at most ",
                               limits_.max_string_bytes, " are accepted"));
    }
    return Value(json(std::move(value)));
  }
  bool binary(json::binary_t& /*value*/) { return Fail("binary values are not JSON"); }

  bool start_object(size_t /*elements*/) { return Open(json::object(), /*is_array=*/false); }
  bool key(json::string_t& key) {
    after_number_ = false;
    Frame& frame = frames_.back();
    if (key.size() > limits_.max_key_bytes) {
      return Fail(absl::StrCat("a key of ", key.size(), " bytes (\"", Excerpt(key), "\"): at most ",
                               limits_.max_key_bytes, " are accepted"));
    }
    if (++frame.entries > limits_.max_object_members) {
      return Fail(absl::StrCat("an object with more than ", limits_.max_object_members, " members"));
    }
    const bool repeated = build_ ? frame.value->contains(key) : !frame.keys.insert(key).second;
    if (repeated) {
      return Fail(absl::StrCat("duplicate key \"", Excerpt(key), "\" (a key may appear once per object)"));
    }
    if (build_) member_ = &(*frame.value)[key];
    return true;
  }
  bool end_object() { return Close(); }
  bool start_array(size_t /*elements*/) { return Open(json::array(), /*is_array=*/true); }
  bool end_array() { return Close(); }

  bool parse_error(size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& error) {
    // `position` counts the bytes read, the offending one included.
    error_offset_ = position == 0 ? 0 : position - 1;
    error_ = DescribeSyntaxError(error.what());
    return false;
  }

  json& document() { return document_; }
  // Set when parsing stopped on an error (from a limit or from the lexer).
  const std::optional<std::string>& error() const { return error_; }
  Position error_position() const { return PositionOf(text_, error_offset_); }

 private:
  struct Frame {
    json* value = nullptr;  // null when only checking
    bool is_array = false;
    size_t entries = 0;
    std::set<std::string> keys;  // only when checking (the object itself knows them when building)
  };

  bool Fail(std::string message) {
    error_offset_ = *last_read_ == nullptr ? 0 : static_cast<size_t>(*last_read_ - text_.data());
    // The lexer ends a number by reading the byte after it; point at the number.
    if (after_number_ && error_offset_ > 0 && !IsNumberByte(text_[error_offset_])) --error_offset_;
    error_ = std::move(message);
    return false;
  }

  static bool IsNumberByte(char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  }

  bool Count() {
    if (++values_ > limits_.max_values) {
      return Fail(absl::StrCat("more than ", limits_.max_values, " values in one document"));
    }
    if (!frames_.empty() && frames_.back().is_array && ++frames_.back().entries > limits_.max_array_elements) {
      return Fail(absl::StrCat("an array with more than ", limits_.max_array_elements, " elements"));
    }
    return true;
  }

  // Where the next value goes: the root, the next array element or the
  // member whose key was just read. Containers on the stack stay in place:
  // only the innermost one grows.
  json* Place(json value) {
    if (!build_) return nullptr;
    if (frames_.empty()) {
      document_ = std::move(value);
      return &document_;
    }
    Frame& frame = frames_.back();
    if (frame.is_array) {
      frame.value->push_back(std::move(value));
      return &frame.value->back();
    }
    *member_ = std::move(value);
    return member_;
  }

  bool Value(json value, bool number = false) {
    after_number_ = number;
    if (!Count()) return false;
    Place(std::move(value));
    return true;
  }

  bool Open(json empty, bool is_array) {
    after_number_ = false;
    if (frames_.size() >= limits_.max_depth) {
      return Fail(absl::StrCat("nesting deeper than ", limits_.max_depth, " levels of arrays and objects"));
    }
    if (!Count()) return false;
    json* placed = Place(std::move(empty));
    frames_.push_back(Frame{placed, is_array, 0, {}});
    return true;
  }

  bool Close() {
    frames_.pop_back();
    return true;
  }

  const JsonLimits& limits_;
  const bool build_;
  absl::string_view text_;
  const char* const* last_read_;
  json document_;
  json* member_ = nullptr;
  std::vector<Frame> frames_;
  size_t values_ = 0;
  bool after_number_ = false;
  std::optional<std::string> error_;
  size_t error_offset_ = 0;
};

absl::StatusOr<json> Parse(absl::string_view text, absl::string_view source, const JsonLimits& limits, bool build) {
  const char* last_read = nullptr;
  BoundedSax sax(limits, build, text, &last_read);
  const TrackingIterator begin(text.data(), &last_read);
  const TrackingIterator end(text.data() + text.size(), &last_read);
  const bool ok = json::sax_parse(begin, end, &sax, nlohmann::detail::input_format_t::json, /*strict=*/true,
                                  /*ignore_comments=*/false);
  if (!ok || sax.error()) {
    const Position at = sax.error_position();
    return absl::InvalidArgumentError(absl::StrCat(source, ": line ", at.line, ", column ", at.column, ": ",
                                                   sax.error().value_or("not valid JSON")));
  }
  return std::move(sax.document());
}

}  // namespace

absl::StatusOr<json> ParseJson(absl::string_view text, absl::string_view source, const JsonLimits& limits) {
  return Parse(text, source, limits, /*build=*/true);
}

absl::Status CheckJson(absl::string_view text, absl::string_view source, const JsonLimits& limits) {
  return Parse(text, source, limits, /*build=*/false).status();
}

absl::StatusOr<json> ReadJsonFile(absl::string_view path, const ReadLimits& read_limits,
                                  const JsonLimits& json_limits) {
  absl::StatusOr<std::string> text = ReadFile(path, read_limits);
  if (!text.ok()) return text.status();
  return ParseJson(*text, path, json_limits);
}

}  // namespace neuroaction::io
