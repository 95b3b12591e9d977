// `neuroaction report DIR [--compare-with OTHER_DIR]`: writes DIR/report/
// from the study's stored runs (coordinator/report/study_report.h), with
// --compare-with also the budget comparison against OTHER_DIR. Exit 2 when
// DIR or OTHER_DIR holds no study or their problems differ, 1 when a run is
// missing or incomplete (each one named) or a figure fails (cli::ExitCode).
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "common/cli/command_line.h"
#include "coordinator/report/study_report.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"

namespace neuroaction::cli {

int RunReportCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) {
    std::fprintf(stderr, "neuroaction report: expected one study directory, got %zu arguments\nusage: neuroaction report DIR [--compare-with OTHER_DIR]\n",
                 args.size());
    return 2;
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("report"));
  spdlog::set_pattern("[%H:%M:%S.%e] %v");
  const absl::Status status = coordinator::report::WriteStudyReport(args[0], absl::GetFlag(FLAGS_compare_with));
  if (!status.ok()) {
    std::fprintf(stderr, "neuroaction report: %s\n", std::string(status.message()).c_str());
    return ExitCode(status);
  }
  return 0;
}

}  // namespace neuroaction::cli
