// The command line of every NeuroAction binary, parsed one way: absl::flags
// underneath, flags spelt as users type them. absl names flags with
// underscores (local_workers); users and the docs write --local-workers, so a
// hyphenated spelling of a defined flag is accepted as that flag. --help
// lists the program's own flags (not absl's built-ins) in the hyphenated
// spelling with their defaults and exits 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace neuroaction::cli {

struct CommandLine {
  // argv[0] first, then every argument that is not a flag, in order.
  std::vector<std::string> positional;
  // Set when the program should exit right away with this code: 0 after
  // --help, 2 after a malformed or unknown flag (already reported on stderr).
  std::optional<int> exit_code;
};

// `usage` is the synopsis printed above the flag list by --help.
CommandLine ParseCommandLine(int argc, char** argv, const std::string& usage);

// The --help text: the usage, then one entry per flag defined by our own
// code, sorted by name: "  --local-workers=0" and its help on the next line.
std::string HelpText(const std::string& usage);

// The exit code rule of every binary: 0 success; 2 a usage error or bad input
// (a malformed or unknown flag, an invalid value, a missing or unreadable
// input file, an existing run directory: InvalidArgument, NotFound,
// OutOfRange, AlreadyExists, PermissionDenied); 1 a failure while running
// (anything else).
int ExitCode(const absl::Status& status);

// `exit_code` once standard output is flushed and checked; when what the
// program printed could not all be written (a full disk behind `> FILE`),
// "<program>: cannot write standard output: <reason>" on stderr and 1 (or
// `exit_code` if it was already a failure), never 0.
int FlushedExitCode(const std::string& program, int exit_code);

// "local_workers" -> "--local-workers".
std::string FlagSpelling(const std::string& absl_name);

}  // namespace neuroaction::cli
