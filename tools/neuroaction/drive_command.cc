// `neuroaction drive --policy FILE.safetensors --seeds S1,S2,...|--test-seeds RUN_DIR [--render OUT]`:
// drives a stored policy (ours or SB3's) and prints JSON lines, one per
// episode {"seed", "length", "speed", "right_lane", "collision"} (that
// episode's reward sums), then {"objectives": [speed, right_lane,
// collision]} over all of them. With --test-seeds the episodes, env and
// objective scaling are the run's (its front_test, bit for bit); with --seeds
// the env is --preset with --config's highway-env dict on top, raw scaling,
// deterministic actions. --render OUT writes OUT/seed-<S>.png, a frame strip
// of each episode.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/cli/command_line.h"
#include "coordinator/report/policy_drive.h"
#include "coordinator/report/run_directory.h"
#include "nlohmann/json.hpp"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/env_flags.h"
#include "tools/neuroaction/flags.h"

namespace neuroaction::cli {
namespace {

namespace report = coordinator::report;

constexpr char kUsage[] =
    "usage: neuroaction drive --policy FILE.safetensors --seeds S1,S2,...|--test-seeds RUN_DIR [--render OUT]";

int UsageError(const std::string& message) {
  std::fprintf(stderr, "neuroaction drive: %s\n%s\n", message.c_str(), kUsage);
  return 2;
}

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "neuroaction drive: %s\n", std::string(status.message()).c_str());
  return ExitCode(status);
}

absl::StatusOr<std::vector<uint64_t>> ParseSeeds(const std::string& text) {
  std::vector<uint64_t> seeds;
  for (absl::string_view item : absl::StrSplit(text, ',')) {
    uint64_t seed = 0;
    if (!absl::SimpleAtoi(item, &seed) || seed > 0xFFFFFFFFull) {
      return absl::InvalidArgumentError(
          absl::StrCat("--seeds: '", item, "' is not a seed in [0, 2^32) (highway-env's reset(seed=...))"));
    }
    seeds.push_back(seed);
  }
  return seeds;
}

// --seeds: the env of --preset and --config, raw objectives, deterministic actions.
absl::StatusOr<problem::ProblemSpec> SpecFromFlags() {
  absl::StatusOr<highway::EnvConfig> env = EnvConfigFromFlags();
  if (!env.ok()) return env.status();
  problem::ProblemSpec spec;
  spec.env = *std::move(env);
  // Input and output sizes follow the env; the hidden layers are the policy file's.
  absl::StatusOr<policy::PolicyArchitecture> architecture = problem::ArchitectureFor(spec.env, {}, policy::Activation::kTanh);
  if (!architecture.ok()) return architecture.status();
  spec.architecture = *architecture;
  return spec;
}

}  // namespace

int RunDriveCommand(const std::vector<std::string>& args) {
  if (!args.empty()) return UsageError(absl::StrCat("unexpected argument '", args[0], "'"));
  const std::string policy_path = absl::GetFlag(FLAGS_policy);
  const std::string seeds_text = absl::GetFlag(FLAGS_seeds);
  const std::string run_dir = absl::GetFlag(FLAGS_test_seeds);
  if (policy_path.empty()) return UsageError("--policy FILE.safetensors is required");
  if (seeds_text.empty() == run_dir.empty()) return UsageError("give exactly one of --seeds and --test-seeds");

  problem::ProblemSpec spec;
  std::vector<uint64_t> seeds;
  if (!run_dir.empty()) {
    absl::StatusOr<report::StoredRun> run = report::LoadRun(run_dir);
    if (!run.ok()) return Fail(run.status());
    absl::StatusOr<report::RunProblem> problem = report::LoadRunProblem(*run);
    if (!problem.ok()) return Fail(problem.status());
    spec = problem->spec;
    seeds = problem->test_seeds;
  } else {
    absl::StatusOr<std::vector<uint64_t>> parsed = ParseSeeds(seeds_text);
    if (!parsed.ok()) return UsageError(std::string(parsed.status().message()));
    seeds = *parsed;
    absl::StatusOr<problem::ProblemSpec> from_flags = SpecFromFlags();
    if (!from_flags.ok()) return Fail(from_flags.status());
    spec = *from_flags;
  }
  absl::StatusOr<policy::MlpPolicy> policy = report::LoadPolicyFor(policy_path, spec);
  if (!policy.ok()) return Fail(policy.status());
  absl::StatusOr<problem::PolicyEvaluation> evaluation = report::DrivePolicy(*policy, spec, seeds);
  if (!evaluation.ok()) return Fail(evaluation.status());
  for (const problem::EpisodeOutcome& episode : evaluation->episodes) {
    const nlohmann::ordered_json line = {{"seed", episode.seed},
                                         {"length", episode.steps},
                                         {"speed", episode.high_speed},
                                         {"right_lane", episode.right_lane},
                                         {"collision", episode.collision}};
    std::printf("%s\n", line.dump().c_str());
  }
  const Eigen::Vector3d& f = evaluation->objectives;
  std::printf("%s\n", nlohmann::ordered_json({{"objectives", {f[0], f[1], f[2]}}}).dump().c_str());
  std::fflush(stdout);

  if (const std::string out = absl::GetFlag(FLAGS_render); !out.empty()) {
    problem::ProblemSpec render_spec = spec;
    render_spec.architecture = policy->architecture();
    for (uint64_t seed : seeds) {
      const std::string path = (std::filesystem::path(out) / absl::StrCat("seed-", seed, ".png")).string();
      if (absl::Status s = report::RenderPolicyStrip(*policy, render_spec, seed, 5, 3, path); !s.ok()) return Fail(s);
      std::fprintf(stderr, "neuroaction drive: frame strip of seed %llu -> %s\n", static_cast<unsigned long long>(seed),
                   path.c_str());
    }
  }
  return 0;
}

}  // namespace neuroaction::cli
