// `neuroaction`: the command-line front end over the simulator, the MOEA
// library and the metrics.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/flags/usage_config.h"
#include "absl/strings/match.h"
#include "absl/strings/string_view.h"
#include "tools/neuroaction/commands.h"

namespace {

constexpr char kUsage[] =
    "neuroaction <subcommand> [flags]\n"
    "\n"
    "Subcommands:\n"
    "  highway replay --scenario FILE --out OUT.json\n"
    "  highway reset  --seed S [--preset NAME | --config CONFIG.json] --out OUT.json\n"
    "  highway bench  --policy idle|random|faster --episodes N [--seed S] [--threads T] [--preset NAME]\n"
    "  highway render --seed S --actions a,b,c|random --out DIR [--preset NAME | --config CONFIG.json]\n"
    "  moea solve --problem P [--objectives M] [--variables N] --algorithm A --population P\n"
    "             --generations G --seed S --out FRONT.csv\n"
    "  hv --ref r1,r2,... FILE.csv\n"
    "  stats --a FILE --b FILE\n"
    "  experiment --suite paper|smoke|large|FILE.json --out DIR [--local-workers N]\n";

}  // namespace

// Every flag of this tool is defined in tools/neuroaction/flags.cc; --help lists them.
bool IsToolFlagFile(absl::string_view filename) { return absl::StrContains(filename, "tools/neuroaction/flags.cc"); }

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(kUsage);
  absl::FlagsUsageConfig usage_config;
  usage_config.contains_help_flags = IsToolFlagFile;
  usage_config.contains_helpshort_flags = IsToolFlagFile;
  absl::SetFlagsUsageConfig(usage_config);
  // absl spells flags with underscores; accept the documented --local-workers too.
  std::vector<std::string> arguments(argv, argv + argc);
  for (std::string& argument : arguments) {
    for (const std::string prefix : {"--local-workers", "-local-workers"}) {
      if (argument == prefix || argument.rfind(prefix + "=", 0) == 0) {
        argument.replace(argument.find("local-workers"), 13, "local_workers");
      }
    }
  }
  std::vector<char*> pointers;
  for (std::string& argument : arguments) pointers.push_back(argument.data());
  std::vector<char*> positional = absl::ParseCommandLine(static_cast<int>(pointers.size()), pointers.data());
  if (positional.size() < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = positional[1];
  const std::vector<std::string> rest(positional.begin() + 2, positional.end());
  if (command == "highway") return neuroaction::cli::RunHighwayCommand(rest);
  if (command == "moea") return neuroaction::cli::RunMoeaCommand(rest);
  if (command == "hv") return neuroaction::cli::RunHvCommand(rest);
  if (command == "stats") return neuroaction::cli::RunStatsCommand(rest);
  if (command == "experiment") return neuroaction::cli::RunExperimentCommand(rest);
  std::fprintf(stderr, "neuroaction: unknown subcommand '%s'\n\n%s", command.c_str(), kUsage);
  return 2;
}
