#include "common/scenario/json_fields.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/io/excerpt.h"

namespace neuroaction::scenario {

std::string Abbreviate(const nlohmann::json& value) {
  if (value.is_string()) return absl::StrCat("\"", io::Excerpt(value.get_ref<const std::string&>()), "\"");
  return io::Excerpt(value.dump());
}

absl::Status Field::Error(const std::string& expected) const {
  return absl::InvalidArgumentError(absl::StrCat(path, ": expected ", expected, ", got ", Abbreviate(value)));
}

absl::StatusOr<Field> Field::Member(const std::string& key) const {
  if (!value.is_object()) return Error(absl::StrCat("an object with field '", key, "'"));
  const auto it = value.find(key);
  if (it == value.end()) {
    return absl::InvalidArgumentError(absl::StrCat(path.empty() ? "" : path + ": ", "missing field '", key, "'"));
  }
  return Field{*it, path.empty() ? key : absl::StrCat(path, ".", key)};
}

absl::StatusOr<Field> Field::Element(size_t index) const {
  if (!value.is_array() || index >= value.size()) {
    return Error(absl::StrCat("an array with an element ", index));
  }
  return Field{value[index], absl::StrCat(path, "[", index, "]")};
}

absl::StatusOr<double> Field::Number() const {
  if (!value.is_number()) return Error("a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) return Error("a finite number");
  return number;
}

absl::StatusOr<int64_t> Field::Integer() const {
  if (value.is_number_integer()) return value.get<int64_t>();
  return Error("an integer");
}

absl::StatusOr<bool> Field::Boolean() const {
  if (!value.is_boolean()) return Error("true or false");
  return value.get<bool>();
}

absl::StatusOr<std::string> Field::String() const {
  if (!value.is_string()) return Error("a string");
  return value.get<std::string>();
}

absl::Status Field::ExpectArray(int size) const {
  if (!value.is_array() || (size >= 0 && value.size() != static_cast<size_t>(size))) {
    return Error(size >= 0 ? absl::StrCat("an array of ", size, " elements") : "an array");
  }
  return absl::OkStatus();
}

absl::Status Field::ExpectObject() const {
  if (!value.is_object()) return Error("an object");
  return absl::OkStatus();
}

}  // namespace neuroaction::scenario
