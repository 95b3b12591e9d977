// Short excerpts of untrusted text for error messages: a bad value is quoted
// by its first few characters only, so a 100 MB string cannot flood a
// terminal or a log.
#pragma once

#include <cstddef>
#include <string>

#include "absl/strings/string_view.h"

namespace neuroaction::io {

inline constexpr size_t kExcerptBytes = 40;

// `text` itself when it has at most `max_bytes` bytes, else its first
// `max_bytes` bytes (cut back to a UTF-8 character boundary) followed by
// "...".
std::string Excerpt(absl::string_view text, size_t max_bytes = kExcerptBytes);

}  // namespace neuroaction::io
