// `neuroaction experiment --suite paper|smoke|large|FILE.json --out DIR
// [--local-workers N | --workers ...]`: runs a suite of experiments
// (coordinator/experiment_suite.h) on this machine's threads or on
// neuroaction-worker processes (coordinator/evaluation_flags.h). One progress line per
// finished run on stderr; the per-generation lines of the runs are kept at
// spdlog's debug level. Exit codes: 0 done, 2 bad suite or an output
// directory holding another study, 1 a failure during a run.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/service/security_flags.h"
#include "coordinator/evaluation_flags.h"
#include "coordinator/experiment_suite.h"
#include "coordinator/run_evaluator.h"
#include "coordinator/suite_config.h"
#include "spdlog/fmt/fmt.h"
#include "spdlog/sinks/stdout_color_sinks.h"
#include "spdlog/spdlog.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/flags.h"

namespace neuroaction::cli {
namespace {

constexpr char kUsage[] =
    "usage: neuroaction experiment --suite paper|smoke|large|FILE.json --out DIR\n"
    "                              [--local-workers N | --workers ADDR,...|dns:///NAME:PORT [--worker-timeout S]\n"
    "                              [--batch-timeout S] [--dns-refresh S] [--tls-ca FILE ...] [--token-file FILE]]";

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "neuroaction experiment: %s\n", std::string(status.message()).c_str());
  const bool bad_input =
      status.code() == absl::StatusCode::kInvalidArgument || status.code() == absl::StatusCode::kFailedPrecondition;
  return bad_input ? 2 : 1;
}

std::string FormatProgress(const coordinator::SuiteProgress& progress) {
  const std::string outcome =
      progress.skipped ? std::string("complete, skipped") : fmt::format("done in {:.2f} s", progress.run_seconds);
  return fmt::format("[{}/{}] {} {}: hv_train {:.6g} hv_test {:.6g} front {}; suite {:.1f} s, eta {:.1f} s",
                     progress.finished, progress.total, progress.run, outcome, progress.hv_train, progress.hv_test,
                     progress.front_size, progress.elapsed_seconds, progress.eta_seconds);
}

}  // namespace

int RunExperimentCommand(const std::vector<std::string>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "neuroaction experiment: unexpected argument '%s'\n%s\n", args[0].c_str(), kUsage);
    return 2;
  }
  const std::string suite_name = absl::GetFlag(FLAGS_suite);
  const std::string out = absl::GetFlag(FLAGS_out);
  if (suite_name.empty() || out.empty()) {
    std::fprintf(stderr, "neuroaction experiment: --suite and --out are required\n%s\n", kUsage);
    return 2;
  }
  // Where the runs are evaluated: as for neuroaction-coordinator (threads of
  // this process, or --workers with the security flags); no --listen here,
  // so no registration.
  absl::StatusOr<service::TransportSecurity> security = service::LoadTransportSecurityFlags();
  if (!security.ok()) return Fail(security.status());
  absl::StatusOr<coordinator::EvaluationChoice> choice =
      coordinator::EvaluationChoiceFromFlags(*security, /*listen=*/false);
  if (!choice.ok()) return Fail(choice.status());
  // MORL-PG trains in this process in any case.
  const int threads = choice->local_threads;

  absl::StatusOr<coordinator::Suite> suite = coordinator::LoadSuite(suite_name);
  if (!suite.ok()) return Fail(suite.status());

  // The runs' own lines (per generation) only with SPDLOG_LEVEL=debug-like
  // settings; the suite's lines always.
  spdlog::set_default_logger(spdlog::stderr_color_mt("experiment"));
  spdlog::set_pattern("[%H:%M:%S.%e] %v");
  spdlog::set_level(spdlog::level::warn);
  std::shared_ptr<spdlog::logger> progress_log = spdlog::stderr_color_mt("suite");
  progress_log->set_pattern("[%H:%M:%S.%e] %v");
  progress_log->set_level(spdlog::level::info);

  const int per_round = static_cast<int>(suite->algorithms.size()) + (suite->baseline ? 1 : 0);
  const std::string evaluation = choice->distributed ? absl::StrCat("workers (", choice->workers_flag, ")")
                                                     : absl::StrCat(threads, " threads");
  progress_log->info("suite {}: {} algorithms{} x {} runs = {} runs, seeds {}..{}, evaluation on {}, output {}",
                     suite->name, suite->algorithms.size(), suite->baseline ? " + morl-pg" : "", suite->runs,
                     per_round * suite->runs, coordinator::SuiteRunSeed(*suite, 0),
                     coordinator::SuiteRunSeed(*suite, suite->runs - 1), evaluation, out);
  coordinator::SuiteOptions options;
  options.training_threads = threads;
  options.make_evaluator = [&choice](const problem::ProblemSpec& spec)
      -> absl::StatusOr<std::unique_ptr<problem::Evaluator>> {
    absl::StatusOr<std::unique_ptr<coordinator::RunEvaluator>> evaluator = coordinator::RunEvaluator::Create(*choice, spec);
    if (!evaluator.ok()) return evaluator.status();
    return std::unique_ptr<problem::Evaluator>(*std::move(evaluator));
  };
  double elapsed = 0.0;
  int skipped = 0;
  options.on_progress = [&](const coordinator::SuiteProgress& progress) {
    progress_log->info(FormatProgress(progress));
    elapsed = progress.elapsed_seconds;
    skipped += progress.skipped;
  };
  if (absl::Status s = coordinator::RunSuite(*suite, out, options); !s.ok()) return Fail(s);
  progress_log->info("suite {} complete: {} runs ({} skipped as complete) in {:.1f} s; {}/suite.json", suite->name,
                     per_round * suite->runs, skipped, elapsed, out);
  return 0;
}

}  // namespace neuroaction::cli
