// `neuroaction highway replay|reset|bench|render`.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/cli/command_line.h"
#include "tools/neuroaction/commands.h"
#include "tools/neuroaction/env_flags.h"
#include "tools/neuroaction/flags.h"
#include "common/highway/env.h"
#include "common/io/excerpt.h"
#include "common/io/file.h"
#include "common/io/json_reader.h"
#include "common/random/numpy_generator.h"
#include "common/render/episode_render.h"
#include "common/scenario/config_json.h"
#include "common/scenario/scene_json.h"
#include "nlohmann/json.hpp"

namespace neuroaction::cli {
namespace {

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "neuroaction highway: %s\n", std::string(status.message()).c_str());
  return ExitCode(status);
}

absl::Status RequireFlag(const std::string& value, const char* flag) {
  if (value.empty()) return absl::InvalidArgumentError(absl::StrCat("--", flag, " is required"));
  return absl::OkStatus();
}

absl::StatusOr<uint64_t> SeedFromFlags(bool required) {
  const std::optional<int64_t> seed = absl::GetFlag(FLAGS_seed);
  if (!seed) {
    if (required) return absl::InvalidArgumentError("--seed is required");
    return 0;
  }
  if (*seed < 0) return absl::InvalidArgumentError(absl::StrCat("--seed=", *seed, ": expected a non-negative integer"));
  return static_cast<uint64_t>(*seed);
}

absl::Status WriteJson(const std::string& path, const nlohmann::json& document) {
  return io::WriteFile(path, document.dump() + "\n");
}

int Replay() {
  const std::string scenario_path = absl::GetFlag(FLAGS_scenario);
  const std::string out = absl::GetFlag(FLAGS_out);
  if (absl::Status s = RequireFlag(scenario_path, "scenario"); !s.ok()) return Fail(s);
  if (absl::Status s = RequireFlag(out, "out"); !s.ok()) return Fail(s);
  absl::StatusOr<scenario::Scenario> loaded = scenario::LoadScenario(scenario_path);
  if (!loaded.ok()) return Fail(loaded.status());
  absl::StatusOr<nlohmann::json> steps = scenario::Replay(*loaded);
  if (!steps.ok()) return Fail(steps.status());
  if (absl::Status s = WriteJson(out, *steps); !s.ok()) return Fail(s);
  std::printf("replayed %zu steps of %s -> %s\n", (*steps)["steps"].size(), scenario_path.c_str(), out.c_str());
  return 0;
}

// The flags `reset` and `render` share: --out, --seed (required), --preset/--config.
struct SceneRequest {
  std::string out;
  uint64_t seed = 0;
  highway::EnvConfig config;
};

absl::StatusOr<SceneRequest> SceneRequestFromFlags() {
  SceneRequest request;
  request.out = absl::GetFlag(FLAGS_out);
  if (absl::Status s = RequireFlag(request.out, "out"); !s.ok()) return s;
  absl::StatusOr<uint64_t> seed = SeedFromFlags(/*required=*/true);
  if (!seed.ok()) return seed.status();
  request.seed = *seed;
  absl::StatusOr<highway::EnvConfig> config = EnvConfigFromFlags();
  if (!config.ok()) return config.status();
  request.config = *std::move(config);
  return request;
}

int Reset() {
  absl::StatusOr<SceneRequest> request = SceneRequestFromFlags();
  if (!request.ok()) return Fail(request.status());
  random::Result<highway::Env> created = highway::Env::Create(request->config);
  if (!created.ok()) return Fail(absl::InvalidArgumentError(created.error()));
  highway::Env& env = created.value();
  env.Reset(request->seed);
  if (absl::Status s = WriteJson(request->out, scenario::InitialRecord(env)); !s.ok()) return Fail(s);
  std::printf("initial scene of seed %llu (%zu vehicles) -> %s\n", static_cast<unsigned long long>(request->seed),
              env.scene().vehicles.size(), request->out.c_str());
  return 0;
}

enum class BenchPolicy { kIdle, kRandom, kFaster };

struct BenchTotals {
  int64_t policy_steps = 0;
  int64_t sim_steps = 0;
  int64_t crashes = 0;
};

// Episodes e = first..last-1 use reset seed `seed + e`; the random policy
// draws its actions like the golden protocol, default_rng(1000 + reset seed).
// Precondition: `config` is valid and `policy`'s actions are in its range.
BenchTotals RunEpisodes(const highway::EnvConfig& config, BenchPolicy policy, uint64_t seed, int first, int last) {
  highway::Env env = highway::Env::Create(config).value();
  BenchTotals totals;
  for (int e = first; e < last; ++e) {
    const uint64_t episode_seed = seed + static_cast<uint64_t>(e);
    env.Reset(episode_seed);
    random::NumpyGenerator actions = random::NumpyGenerator::FromSeed(1000 + episode_seed);
    const int64_t steps_before = env.scene().steps;
    while (true) {
      int action = 1;
      if (policy == BenchPolicy::kFaster) action = 3;
      if (policy == BenchPolicy::kRandom) action = static_cast<int>(actions.Integers(0, env.num_actions()).value());
      const highway::StepResult& result = env.Step(action);
      ++totals.policy_steps;
      if (result.terminated || result.truncated) {
        totals.crashes += result.crashed ? 1 : 0;
        break;
      }
    }
    totals.sim_steps += env.scene().steps - steps_before;
  }
  return totals;
}

int Bench() {
  // --policy is shared with `drive` (a policy file there); bench's default is idle.
  const std::string policy_name = absl::GetFlag(FLAGS_policy).empty() ? "idle" : absl::GetFlag(FLAGS_policy);
  BenchPolicy policy;
  if (policy_name == "idle") {
    policy = BenchPolicy::kIdle;
  } else if (policy_name == "random") {
    policy = BenchPolicy::kRandom;
  } else if (policy_name == "faster") {
    policy = BenchPolicy::kFaster;
  } else {
    return Fail(absl::InvalidArgumentError(
        absl::StrCat("--policy=", io::Excerpt(policy_name), ": expected idle, random or faster")));
  }
  const int episodes = absl::GetFlag(FLAGS_episodes);
  const int threads = absl::GetFlag(FLAGS_threads);
  if (episodes < 1) return Fail(absl::InvalidArgumentError(absl::StrCat("--episodes=", episodes, ": expected >= 1")));
  if (threads < 1 || threads > 1024) {
    return Fail(absl::InvalidArgumentError(absl::StrCat("--threads=", threads, ": expected 1..1024")));
  }
  absl::StatusOr<uint64_t> seed = SeedFromFlags(/*required=*/false);
  if (!seed.ok()) return Fail(seed.status());
  absl::StatusOr<highway::EnvConfig> config = EnvConfigFromFlags();
  if (!config.ok()) return Fail(config.status());
  {
    const random::Result<highway::Env> probe = highway::Env::Create(*config);
    if (!probe.ok()) return Fail(absl::InvalidArgumentError(probe.error()));
    // idle is 1 and faster 3 in the full action set; a reduced one may lack them.
    const int fixed_action = policy == BenchPolicy::kFaster ? 3 : 1;
    if (const random::Result<void> valid = probe.value().CheckAction(fixed_action);
        policy != BenchPolicy::kRandom && !valid.ok()) {
      return Fail(absl::InvalidArgumentError(
          absl::StrCat("--policy=", policy_name, ": ", valid.error(), " (the config's action space)")));
    }
  }

  std::vector<BenchTotals> per_thread(static_cast<size_t>(threads));
  const auto start = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
      const int first = static_cast<int>(static_cast<int64_t>(episodes) * t / threads);
      const int last = static_cast<int>(static_cast<int64_t>(episodes) * (t + 1) / threads);
      workers.emplace_back([&, t, first, last] {
        per_thread[static_cast<size_t>(t)] = RunEpisodes(*config, policy, *seed, first, last);
      });
    }
    for (std::thread& worker : workers) worker.join();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BenchTotals totals;
  for (const BenchTotals& t : per_thread) {
    totals.policy_steps += t.policy_steps;
    totals.sim_steps += t.sim_steps;
    totals.crashes += t.crashes;
  }
  const nlohmann::json line = {
      {"preset", absl::GetFlag(FLAGS_preset)},
      {"policy", policy_name},
      {"episodes", episodes},
      {"threads", threads},
      {"policy_steps", totals.policy_steps},
      {"episodes_per_s", episodes / wall},
      {"policy_steps_per_s", static_cast<double>(totals.policy_steps) / wall},
      {"sim_steps_per_s", static_cast<double>(totals.sim_steps) / wall},
      {"mean_episode_length", static_cast<double>(totals.policy_steps) / episodes},
      {"crash_rate", static_cast<double>(totals.crashes) / episodes},
      {"wall_seconds", wall},
  };
  std::printf("%s\n", line.dump().c_str());
  return 0;
}

absl::StatusOr<std::vector<int>> ParseActions(const std::string& text, int num_actions, uint64_t seed) {
  std::vector<int> actions;
  if (text == "random") {
    // As the golden protocol: default_rng(1000 + seed).integers(0, 5), enough for a full episode.
    random::NumpyGenerator rng = random::NumpyGenerator::FromSeed(1000 + seed);
    for (int t = 0; t < 1000; ++t) actions.push_back(static_cast<int>(rng.Integers(0, num_actions).value()));
    return actions;
  }
  for (absl::string_view item : absl::StrSplit(text, ',')) {
    int action = 0;
    if (!absl::SimpleAtoi(item, &action) || action < 0 || action >= num_actions) {
      return absl::InvalidArgumentError(absl::StrCat("--actions: '", io::Excerpt(item), "' is not an action in 0..",
                                                     num_actions - 1, " (or use --actions=random)"));
    }
    actions.push_back(action);
  }
  return actions;
}

int Render() {
  absl::StatusOr<SceneRequest> request = SceneRequestFromFlags();
  if (!request.ok()) return Fail(request.status());
  const random::Result<highway::Env> probe = highway::Env::Create(request->config);
  if (!probe.ok()) return Fail(absl::InvalidArgumentError(probe.error()));
  const int num_actions = probe.value().num_actions();
  absl::StatusOr<std::vector<int>> actions = ParseActions(absl::GetFlag(FLAGS_actions), num_actions, request->seed);
  if (!actions.ok()) return Fail(actions.status());
  if (absl::Status s = render::RenderEpisode(request->config, request->seed, *actions, request->out,
                                             render::RenderOptions{});
      !s.ok()) {
    return Fail(s);
  }
  std::printf("frames and strip.png -> %s\n", request->out.c_str());
  return 0;
}

}  // namespace

int RunHighwayCommand(const std::vector<std::string>& args) {
  const std::string usage = "usage: neuroaction highway replay|reset|bench|render [flags] (see --help)";
  if (args.size() != 1) {
    std::fprintf(stderr, "%s\n", usage.c_str());
    return 2;
  }
  if (args[0] == "replay") return Replay();
  if (args[0] == "reset") return Reset();
  if (args[0] == "bench") return Bench();
  if (args[0] == "render") return Render();
  std::fprintf(stderr, "neuroaction highway: unknown command '%s'\n%s\n", args[0].c_str(), usage.c_str());
  return 2;
}

}  // namespace neuroaction::cli
