// The one bounded JSON reading path of every JSON input (config files,
// scenario files plain and gzip, experiment configs, safetensors headers).
//
// nlohmann's DOM parser accepts any depth, any string and array length and
// silently keeps the last of two equal keys; values it builds without limit
// then crash or exhaust memory later (a 100,000-deep value overflows the
// stack of dump()). This reader drives nlohmann's iterative SAX parser and
// refuses, at the point where the input breaks a limit:
//   nesting deeper than max_depth, a string or key longer than its cap, an
//   array or object with too many entries, too many values in all, a key
//   repeated within one object,
// with the line and column of the offending byte and at most a short excerpt
// of the bad text. The text itself is bounded by the file reader's caps
// (common/io/file.h).
#pragma once

#include <cstddef>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/io/file.h"
#include "nlohmann/json.hpp"

namespace neuroaction::io {

struct JsonLimits {
  size_t max_depth = 64;                  // arrays and objects inside each other
  size_t max_string_bytes = size_t{1} << 20;  // one string value, after unescaping
  size_t max_key_bytes = 1024;
  size_t max_array_elements = 1'000'000;  // in one array
  size_t max_object_members = 100'000;    // in one object
  size_t max_values = 4'000'000;          // in the whole document
};

// InvalidArgument "<source>: line L, column C: <what>" for malformed JSON
// (nlohmann's description, its "last read" token cut to an excerpt) and for
// every limit above.
absl::StatusOr<nlohmann::json> ParseJson(absl::string_view text, absl::string_view source,
                                         const JsonLimits& limits = {});

// The same checks without building the document: the pre-check of inputs
// that another parser (protobuf's JSON mapping) reads afterwards.
absl::Status CheckJson(absl::string_view text, absl::string_view source, const JsonLimits& limits = {});

// ReadFile (bounded, .gz inflated) then ParseJson with the path as source.
absl::StatusOr<nlohmann::json> ReadJsonFile(absl::string_view path, const ReadLimits& read_limits = {},
                                            const JsonLimits& json_limits = {});

}  // namespace neuroaction::io
