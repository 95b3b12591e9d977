// `neuroaction`: the command-line front end over the simulator, the MOEA
// library and the metrics.
#include <cstdio>
#include <string>
#include <vector>

#include "common/cli/command_line.h"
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
    "  experiment --suite paper|smoke|large|FILE.json --out DIR [--local-workers N]\n"
    "  report DIR [--compare-with OTHER_DIR]\n"
    "  select DIR --knee | --prefer speed=0.7,right_lane=0.3 | --max collision=0 [--on test|train]\n"
    "  drive --policy FILE.safetensors --seeds S1,S2,...|--test-seeds RUN_DIR [--render OUT]\n";

int Run(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(argc, argv, kUsage);
  if (command_line.exit_code) return *command_line.exit_code;
  const std::vector<std::string>& positional = command_line.positional;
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
  if (command == "report") return neuroaction::cli::RunReportCommand(rest);
  if (command == "select") return neuroaction::cli::RunSelectCommand(rest);
  if (command == "drive") return neuroaction::cli::RunDriveCommand(rest);
  std::fprintf(stderr, "neuroaction: unknown subcommand '%s'\n\n%s", command.c_str(), kUsage);
  return 2;
}

}  // namespace

// What a subcommand printed (a JSON line, a table) is checked to have been
// written: `neuroaction moea solve > FILE` on a full disk exits 1, not 0.
int main(int argc, char** argv) { return neuroaction::cli::FlushedExitCode("neuroaction", Run(argc, argv)); }
