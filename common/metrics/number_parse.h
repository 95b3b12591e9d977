// Numbers read from text files and flags: a whole string that is one finite
// number, read with std::from_chars so the locale never changes the decimal
// separator.
#pragma once

#include "absl/strings/string_view.h"

namespace neuroaction::metrics {

// True, with *value set, when `text` (surrounding ASCII whitespace and one
// leading '+' allowed) is a finite number and nothing else.
bool ParseFiniteNumber(absl::string_view text, double* value);

}  // namespace neuroaction::metrics
