// The run store's size and commit time for long runs, without simulating
// them: SqliteRunStore commits generations of a real NSGA-II (its actual
// AlgorithmState, D = 2053 decision variables) told synthetic objectives, as
// the coordinator would after each generation (docs/benchmarks.md, "Run store").
//
//   bench_run_store [--evaluations 1000,10000,100000] [--population 50] [--record-episodes] [--dir /tmp]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/cli/command_line.h"
#include "common/moea/algorithm_registry.h"
#include "common/policy/architecture.h"
#include "common/problem/objectives.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/experiment_config.h"
#include "coordinator/sqlite_run_store.h"

ABSL_FLAG(std::string, evaluations, "1000,10000,100000", "Run lengths to measure, comma-separated");
ABSL_FLAG(int, population, 50, "Candidates per generation");
ABSL_FLAG(bool, record_episodes, false, "Record per-episode outcomes too");
ABSL_FLAG(std::string, dir, "/tmp", "Where the stores are written (and removed)");

namespace {

namespace coordinator = neuroaction::coordinator;

struct Measurement {
  int64_t evaluations = 0;
  uintmax_t bytes = 0;
  double mean_commit_ms = 0;
  double max_commit_ms = 0;
};

absl::StatusOr<Measurement> Measure(int64_t evaluations, int population, bool episodes, const std::string& dir) {
  neuroaction::proto::ExperimentConfig config;
  config.set_population(population);
  config.set_evaluations(static_cast<int>(evaluations));
  absl::StatusOr<coordinator::ExperimentSettings> settings = coordinator::ResolveExperimentConfig(config);
  if (!settings.ok()) return settings.status();
  const std::string path =
      (std::filesystem::path(dir) / absl::StrCat("bench_run_store_", ::getpid(), ".sqlite")).string();
  std::filesystem::remove(path);

  const int64_t dimension = neuroaction::policy::ParameterCount(settings->problem.architecture);
  neuroaction::moea::AlgorithmSetup setup;
  setup.bounds.lower = Eigen::VectorXd::Constant(dimension, -1.0);
  setup.bounds.upper = Eigen::VectorXd::Constant(dimension, 1.0);
  setup.num_objectives = neuroaction::problem::kObjectiveCount;
  setup.population_size = population;
  setup.seed = 1;
  absl::StatusOr<std::unique_ptr<neuroaction::moea::Algorithm>> algorithm =
      neuroaction::moea::MakeAlgorithm("nsga2", setup);
  if (!algorithm.ok()) return algorithm.status();

  Measurement measurement;
  measurement.evaluations = evaluations;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double total_ms = 0;
  const int64_t generations = evaluations / population;
  {
    absl::StatusOr<std::unique_ptr<coordinator::SqliteRunStore>> store =
        coordinator::SqliteRunStore::Create(path, *settings, {.record_episodes = episodes});
    if (!store.ok()) return store.status();
    for (int64_t g = 1; g <= generations; ++g) {
      absl::StatusOr<neuroaction::moea::DecisionMatrix> batch = (*algorithm)->Ask();
      if (!batch.ok()) return batch.status();
      neuroaction::problem::BatchEvaluation evaluation;
      evaluation.objectives.resize(population, 3);
      coordinator::GenerationRecord record;
      record.generation = g;
      record.evaluations = g * population;
      record.episode_seeds = neuroaction::problem::TrainingSeeds(settings->seed, g, settings->episodes_per_evaluation);
      for (int i = 0; i < population; ++i) {
        evaluation.objectives.row(i) << -40.0 * unit(rng), -40.0 * unit(rng), unit(rng) < 0.5 ? 1.0 : 0.0;
        if (!episodes) continue;
        std::vector<neuroaction::problem::EpisodeOutcome> row;
        for (uint64_t seed : record.episode_seeds) {
          neuroaction::problem::EpisodeOutcome e;
          e.seed = seed;
          e.steps = 1 + static_cast<int>(39 * unit(rng));
          e.high_speed = e.steps * unit(rng);
          e.right_lane = e.steps * unit(rng);
          e.collision = e.steps < 40 ? 1.0 : 0.0;
          e.on_road = e.steps;
          e.reward = e.steps * unit(rng);
          e.crashed = e.steps < 40;
          e.truncated = !e.crashed;
          row.push_back(e);
        }
        evaluation.episodes.push_back(std::move(row));
      }
      if (absl::Status s = (*algorithm)->Tell(*batch, {evaluation.objectives, {}}); !s.ok()) return s;
      neuroaction::proto::AlgorithmState state;
      if (absl::Status s = (*algorithm)->SaveState(&state); !s.ok()) return s;
      const coordinator::GenerationReport report{.record = record,
                                                 .population_decisions = (*algorithm)->PopulationDecisions(),
                                                 .population_objectives = (*algorithm)->PopulationObjectives(),
                                                 .algorithm_state = state,
                                                 .first_candidate = (g - 1) * population,
                                                 .candidates = *batch,
                                                 .evaluation = evaluation};
      const auto start = std::chrono::steady_clock::now();
      if (absl::Status s = (*store)->CommitGeneration(report); !s.ok()) return s;
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      total_ms += ms;
      measurement.max_commit_ms = std::max(measurement.max_commit_ms, ms);
    }
  }  // closing the store folds the write-ahead log into the file
  measurement.mean_commit_ms = generations > 0 ? total_ms / static_cast<double>(generations) : 0.0;
  measurement.bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  return measurement;
}

}  // namespace

int main(int argc, char** argv) {
  const neuroaction::cli::CommandLine command_line = neuroaction::cli::ParseCommandLine(
      argc, argv,
      "Size and commit time of DIR/run.sqlite for long runs.\n"
      "  bench_run_store [--evaluations 1000,10000,100000] [--population 50] [--record-episodes] [--dir /tmp]");
  if (command_line.exit_code) return *command_line.exit_code;
  std::vector<int64_t> runs;
  for (absl::string_view field : absl::StrSplit(absl::GetFlag(FLAGS_evaluations), ',')) {
    int64_t evaluations = 0;
    if (!absl::SimpleAtoi(field, &evaluations) || evaluations < 1) {
      std::fprintf(stderr, "bench_run_store: --evaluations: '%s' is not a positive integer\n",
                   std::string(field).c_str());
      return 2;
    }
    runs.push_back(evaluations);
  }
  const bool episodes = absl::GetFlag(FLAGS_record_episodes);
  std::printf("population %d, episodes %s\n", absl::GetFlag(FLAGS_population), episodes ? "recorded" : "not recorded");
  std::printf("%12s %14s %18s %16s %16s\n", "evaluations", "bytes", "bytes/1000 eval", "commit ms mean",
              "commit ms max");
  std::vector<Measurement> done;
  for (int64_t evaluations : runs) {
    absl::StatusOr<Measurement> m =
        Measure(evaluations, absl::GetFlag(FLAGS_population), episodes, absl::GetFlag(FLAGS_dir));
    if (!m.ok()) {
      std::fprintf(stderr, "bench_run_store: %s\n", std::string(m.status().message()).c_str());
      return 1;
    }
    // Growth per 1000 evaluations since the previous (shorter) run.
    std::string growth = "-";
    if (!done.empty() && m->evaluations > done.back().evaluations) {
      const double bytes = static_cast<double>(m->bytes) - static_cast<double>(done.back().bytes);
      growth = absl::StrCat(
          static_cast<int64_t>(1000.0 * bytes / static_cast<double>(m->evaluations - done.back().evaluations)));
    }
    std::printf("%12lld %14ju %18s %16.2f %16.2f\n", static_cast<long long>(m->evaluations), m->bytes, growth.c_str(),
                m->mean_commit_ms, m->max_commit_ms);
    done.push_back(*m);
  }
  return 0;
}
