// Typed reads of JSON fields with errors that name the field's path, the
// value found and what was expected, e.g.
//   initial.vehicles[3].position: expected [x, y] (two numbers), got "abc".
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace neuroaction::scenario {

// A JSON value together with the path it was found at.
struct Field {
  const nlohmann::json& value;
  std::string path;

  absl::StatusOr<Field> Member(const std::string& key) const;
  absl::StatusOr<Field> Element(size_t index) const;
  bool Has(const std::string& key) const { return value.is_object() && value.contains(key); }

  absl::StatusOr<double> Number() const;
  absl::StatusOr<int64_t> Integer() const;
  absl::StatusOr<bool> Boolean() const;
  absl::StatusOr<std::string> String() const;
  // An array of exactly `size` elements (any size when size < 0).
  absl::Status ExpectArray(int size = -1) const;
  absl::Status ExpectObject() const;

  absl::Status Error(const std::string& expected) const;
};

// A short rendering of a JSON value for error messages (an excerpt of its
// text, common/io/excerpt.h).
std::string Abbreviate(const nlohmann::json& value);

}  // namespace neuroaction::scenario
