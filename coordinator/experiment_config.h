// The experiment configuration: proto/experiment.proto's ExperimentConfig,
// read from JSON (unknown fields rejected), resolved into typed settings with
// every default filled in and every value range-checked, and written back as
// the fully resolved JSON that summary.json records.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/experiment.pb.h"
#include "common/problem/objective_set.h"
#include "common/problem/problem_spec.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator {

// Paper defaults (README "Running an experiment (one machine)").
inline constexpr char kDefaultAlgorithm[] = "nsga2";
inline constexpr int kDefaultPopulation = 50;
inline constexpr int kDefaultEvaluations = 1000;
inline constexpr int kDefaultEpisodesPerEvaluation = 2;
inline constexpr int kDefaultTestSeeds = 100;
inline constexpr char kDefaultEnvPreset[] = "highway-v0";

// Config field noise_handling (proto/experiment.proto).
enum class NoiseHandling { kNone, kReevaluate, kAverage };

// "none", "reevaluate", "average".
const char* NoiseHandlingName(NoiseHandling handling);

struct ExperimentSettings {
  std::string algorithm;
  // As configured; absent fields mean the algorithm's published defaults.
  neuroaction::proto::AlgorithmParameters algorithm_parameters;
  int population = 0;  // requested (the algorithm may use fewer, see GenerationLoop)
  int evaluations = 0;
  int episodes_per_evaluation = 0;
  uint64_t seed = 0;
  int test_seeds = 0;
  std::string env_preset;
  // The env (preset plus env_config), the architecture, scaling and action mode.
  problem::ProblemSpec problem;
  double lower_bound = 0;
  double upper_bound = 0;
  // What the MOEA optimises; the reference point has one value per objective.
  problem::ObjectiveSet objective_set = problem::ObjectiveSet::kPaper;
  Eigen::VectorXd reference_point = Eigen::VectorXd::Zero(problem::kObjectiveCount);
  // Whether survivors are re-evaluated every generation (GenerationLoop).
  NoiseHandling noise_handling = NoiseHandling::kNone;
};

// JSON text -> config. InvalidArgument for malformed JSON, an unknown field
// or a value of the wrong type; the message starts with `source` (a file
// name) and carries protobuf's description, which names the field.
absl::StatusOr<neuroaction::proto::ExperimentConfig> ParseExperimentConfig(std::string_view json,
                                                                           std::string_view source);

// ParseExperimentConfig of a file's contents.
absl::StatusOr<neuroaction::proto::ExperimentConfig> LoadExperimentConfig(const std::string& path);

// Values given on the command line, replacing the config's; an error about
// one of them names the flag (--population), not the config field.
struct ExperimentOverrides {
  std::optional<std::string> algorithm;
  std::optional<uint64_t> seed;
  std::optional<int> evaluations;
  std::optional<int> population;
};

// Defaults filled in and every field checked; InvalidArgument naming the
// first bad field (e.g. "config field population = 0: expected an integer in
// [2, 100000]", or "--population=0: ..." when the flag gave it). What runs
// the settings checks their memory first (CheckRunMemory); reading a past
// run's config does not.
absl::StatusOr<ExperimentSettings> ResolveExperimentConfig(const neuroaction::proto::ExperimentConfig& config,
                                                           const ExperimentOverrides& overrides = {});

// The run's peak memory, estimated before anything is allocated: the
// algorithm's population matrices and non-dominated sort
// (moea::PopulationRunMemory over the policy's dimension), the loop's copies
// of the population (the batch sent for evaluation, the saved algorithm
// state), and per evaluation thread a decoded policy with its activations and
// an Env. InvalidArgument with the figure, its terms and the limit when it
// exceeds io::MemoryLimitBytes(); `population_name` is how the message names
// the population ("population", or "--population" when the flag set it).
absl::Status CheckRunMemory(const ExperimentSettings& settings, int threads,
                            const std::string& population_name = "population");

// The config with every field set to its resolved value (env_config is the
// full highway-env dict of the env), so that resolving it again gives the
// same settings. InternalError only if protobuf refuses the env dict as a
// Struct.
absl::StatusOr<neuroaction::proto::ExperimentConfig> ResolvedConfig(const ExperimentSettings& settings);

// A config as a JSON object with snake_case keys and the seed as a number
// (the protobuf mapping would print 64-bit integers as strings).
// InternalError only if protobuf cannot print it.
absl::StatusOr<nlohmann::json> ConfigToJson(const neuroaction::proto::ExperimentConfig& config);

// ConfigToJson(ResolvedConfig(settings)): the "config" that summary.json
// and suite.json record.
absl::StatusOr<nlohmann::json> ResolvedConfigJson(const ExperimentSettings& settings);

}  // namespace neuroaction::coordinator
