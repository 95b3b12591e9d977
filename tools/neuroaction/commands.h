// Subcommands of the `neuroaction` tool. Each receives the positional
// arguments after its own name (flags are already parsed) and returns the
// process exit code; errors are printed to stderr by the subcommand.
#pragma once

#include <string>
#include <vector>

namespace neuroaction::cli {

int RunHighwayCommand(const std::vector<std::string>& args);
int RunMoeaCommand(const std::vector<std::string>& args);
int RunHvCommand(const std::vector<std::string>& args);
int RunStatsCommand(const std::vector<std::string>& args);
int RunExperimentCommand(const std::vector<std::string>& args);
int RunReportCommand(const std::vector<std::string>& args);
int RunSelectCommand(const std::vector<std::string>& args);
int RunDriveCommand(const std::vector<std::string>& args);

}  // namespace neuroaction::cli
