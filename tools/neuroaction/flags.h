// Flags of the `neuroaction` command-line tool. All subcommands share one
// flag namespace (absl::flags is process-wide), so every flag is declared
// here once and each subcommand reads the ones it documents.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "absl/flags/declare.h"

// Shared by several subcommands.
ABSL_DECLARE_FLAG(std::optional<int64_t>, seed);
ABSL_DECLARE_FLAG(std::string, out);
ABSL_DECLARE_FLAG(int, threads);
ABSL_DECLARE_FLAG(std::string, config);

// highway ...
ABSL_DECLARE_FLAG(std::string, scenario);
ABSL_DECLARE_FLAG(std::string, preset);
ABSL_DECLARE_FLAG(std::string, policy);
ABSL_DECLARE_FLAG(int, episodes);
ABSL_DECLARE_FLAG(std::string, actions);

// moea solve
ABSL_DECLARE_FLAG(std::string, problem);
ABSL_DECLARE_FLAG(int, objectives);
ABSL_DECLARE_FLAG(int, variables);
ABSL_DECLARE_FLAG(std::string, algorithm);
ABSL_DECLARE_FLAG(int, population);
ABSL_DECLARE_FLAG(int, generations);

// hv
ABSL_DECLARE_FLAG(std::string, ref);

// experiment
ABSL_DECLARE_FLAG(std::string, suite);
// and the evaluation flags of coordinator/evaluation_flags.h (--local-workers,
// --workers, ...) with the security flags of common/service/security_flags.h.

// report
ABSL_DECLARE_FLAG(std::string, compare_with);

// select
ABSL_DECLARE_FLAG(bool, knee);
ABSL_DECLARE_FLAG(std::string, prefer);
ABSL_DECLARE_FLAG(std::string, max);
ABSL_DECLARE_FLAG(std::string, on);

// drive (and --policy, --preset, --config)
ABSL_DECLARE_FLAG(std::string, seeds);
ABSL_DECLARE_FLAG(std::string, test_seeds);
ABSL_DECLARE_FLAG(std::string, render);

// stats
ABSL_DECLARE_FLAG(std::string, a);
ABSL_DECLARE_FLAG(std::string, b);
