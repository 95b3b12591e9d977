#include "common/cli/command_line.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <utility>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/reflection.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace neuroaction::cli {
namespace {

// absl's own flags (--flagfile, --fromenv, --helpfull, ...) are defined in
// abseil's sources; ours everywhere else.
bool IsOwnFlag(const absl::CommandLineFlag& flag) {
  const std::string file = flag.Filename();
  return !absl::StrContains(file, "absl/") && !absl::StrContains(file, "abseil");
}

bool IsHelpRequest(std::string_view argument) {
  return argument == "--help" || argument == "-help" || argument == "-h" || argument == "--helpfull" ||
         argument == "--helpshort";
}

// The flag an argument's name refers to, accepting hyphens for underscores.
absl::CommandLineFlag* FindFlag(const std::string& name) {
  absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
  if (flag == nullptr) flag = absl::FindCommandLineFlag(absl::StrReplaceAll(name, {{"-", "_"}}));
  return flag != nullptr && IsOwnFlag(*flag) ? flag : nullptr;
}

}  // namespace

int ExitCode(const absl::Status& status) {
  switch (status.code()) {
    case absl::StatusCode::kOk:
      return 0;
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kNotFound:
    case absl::StatusCode::kOutOfRange:
    case absl::StatusCode::kAlreadyExists:
    case absl::StatusCode::kPermissionDenied:
      return 2;
    default:
      return 1;
  }
}

int FlushedExitCode(const std::string& program, int exit_code) {
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && !std::ferror(stdout)) return exit_code;
  std::fprintf(stderr, "%s: cannot write standard output: %s\n", program.c_str(),
               flushed ? "write error" : std::strerror(error));
  return exit_code == 0 ? 1 : exit_code;
}

std::string FlagSpelling(const std::string& absl_name) {
  return absl::StrCat("--", absl::StrReplaceAll(absl_name, {{"_", "-"}}));
}

std::string HelpText(const std::string& usage) {
  std::vector<const absl::CommandLineFlag*> flags;
  for (const auto& [name, flag] : absl::GetAllFlags()) {
    if (IsOwnFlag(*flag)) flags.push_back(flag);
  }
  std::sort(flags.begin(), flags.end(),
            [](const absl::CommandLineFlag* a, const absl::CommandLineFlag* b) { return a->Name() < b->Name(); });
  std::string text = absl::StrCat(usage, "\n\nFlags (default after '='):\n");
  for (const absl::CommandLineFlag* flag : flags) {
    std::string value = flag->DefaultValue();
    if (value.empty()) value = flag->IsOfType<std::string>() ? "\"\"" : "(unset)";
    absl::StrAppend(&text, "  ", FlagSpelling(std::string(flag->Name())), "=", value, "\n      ", flag->Help(),
                    "\n");
  }
  return text;
}

CommandLine ParseCommandLine(int argc, char** argv, const std::string& usage) {
  CommandLine result;
  const std::string program = argc > 0 ? argv[0] : "neuroaction";
  result.positional.push_back(program);
  auto fail = [&](const std::string& message) {
    std::fprintf(stderr, "%s: %s (see --help)\n", program.c_str(), message.c_str());
    result.exit_code = 2;
    return result;
  };
  bool only_positional = false;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (only_positional || argument.size() < 2 || argument[0] != '-') {
      result.positional.push_back(argument);
      continue;
    }
    if (argument == "--") {
      only_positional = true;
      continue;
    }
    if (IsHelpRequest(argument)) {
      std::fputs(HelpText(usage).c_str(), stdout);
      result.exit_code = 0;
      return result;
    }
    const size_t dashes = argument[1] == '-' ? 2 : 1;
    const size_t equals = argument.find('=');
    const std::string name = argument.substr(dashes, equals == std::string::npos ? std::string::npos : equals - dashes);
    absl::CommandLineFlag* flag = FindFlag(name);
    std::optional<std::string> value;
    if (equals != std::string::npos) value = argument.substr(equals + 1);
    if (flag == nullptr) {
      // --noverbose / --no-verbose for a boolean --verbose.
      for (const std::string prefix : {"no-", "no"}) {
        absl::CommandLineFlag* negated = absl::StartsWith(name, prefix) ? FindFlag(name.substr(prefix.size())) : nullptr;
        if (negated != nullptr && negated->IsOfType<bool>() && !value.has_value()) {
          flag = negated;
          value = "false";
          break;
        }
      }
    }
    if (flag == nullptr) return fail(absl::StrCat("unknown flag ", FlagSpelling(name)));
    const std::string spelling = FlagSpelling(std::string(flag->Name()));
    if (!value.has_value()) {
      if (flag->IsOfType<bool>()) {
        value = "true";
      } else if (i + 1 < argc) {
        value = argv[++i];
      } else {
        return fail(absl::StrCat(spelling, " needs a value"));
      }
    }
    std::string error;
    if (!flag->ParseFrom(*value, &error)) {
      // absl's message names the flag by its underscored name.
      error = absl::StrReplaceAll(error, {{absl::StrCat("'", flag->Name(), "'"), spelling}});
      return fail(absl::StrCat(spelling, "=", value->substr(0, 40), value->size() > 40 ? "..." : "", ": ", error));
    }
  }
  return result;
}

}  // namespace neuroaction::cli
