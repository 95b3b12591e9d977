// The environment the --preset and --config flags describe, shared by the
// subcommands that build one (highway reset/bench/render, drive).
#pragma once

#include "absl/status/statusor.h"
#include "common/highway/config.h"

namespace neuroaction::cli {

// --preset (highway-v0 or highway-fast-v0) with --config's highway-env dict
// applied on top; InvalidArgument naming the preset or the file and key.
absl::StatusOr<highway::EnvConfig> EnvConfigFromFlags();

}  // namespace neuroaction::cli
