#include "coordinator/experiment_config.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/highway/config.h"
#include "common/io/excerpt.h"
#include "common/io/file.h"
#include "common/io/memory_limit.h"
#include "common/io/json_reader.h"
#include "common/metrics/number_format.h"
#include "common/moea/algorithm_registry.h"
#include "common/moea/memory_estimate.h"
#include "common/policy/architecture.h"
#include "common/problem/objectives.h"
#include "common/scenario/config_json.h"
#include "common/status/status_macros.h"
#include "google/protobuf/struct.pb.h"
#include "google/protobuf/util/json_util.h"

namespace neuroaction::coordinator {
namespace {

using neuroaction::proto::AlgorithmParameters;
using neuroaction::proto::ExperimentConfig;

constexpr int kMaxPopulation = 100000;
constexpr int kMaxEpisodes = 10000;
constexpr int kMaxTestSeeds = 100000;
constexpr int kMaxHiddenLayers = 16;

// protobuf's description names the field and may quote the bad value whole;
// it is cut to a readable length.
std::string ProtobufMessage(const google::protobuf::util::Status& status) {
  return io::Excerpt(absl::string_view(status.message().data(), status.message().size()), 200);
}

// A string value as messages quote it: its first characters only.
std::string Quoted(const std::string& value) { return absl::StrCat("\"", io::Excerpt(value), "\""); }

absl::Status FieldError(std::string_view field, const std::string& value, std::string_view expected) {
  return absl::InvalidArgumentError(
      absl::StrCat("config field ", std::string(field), " = ", value, ": expected ", std::string(expected)));
}

absl::StatusOr<int> IntInRange(std::string_view field, bool present, int value, int fallback, int low, int high) {
  if (!present) return fallback;
  if (value < low || value > high) {
    return FieldError(field, absl::StrCat(value), absl::StrCat("an integer in [", low, ", ", high, "]"));
  }
  return value;
}

absl::Status CheckProbability(std::string_view field, bool present, double value) {
  if (present && !(value >= 0.0 && value <= 1.0)) {
    return FieldError(field, metrics::FormatNumber(value), "a probability in [0, 1]");
  }
  return absl::OkStatus();
}

absl::Status CheckDistributionIndex(std::string_view field, bool present, double value) {
  if (present && !(std::isfinite(value) && value >= 0.0)) {
    return FieldError(field, metrics::FormatNumber(value), "a finite distribution index >= 0");
  }
  return absl::OkStatus();
}

// Settings that only some algorithms have (the registry says which) are
// rejected for the others, so a typo in the algorithm name cannot silently
// drop them.
absl::Status CheckApplies(absl::string_view parameter, bool present, const moea::AlgorithmEntry& algorithm) {
  if (!present || moea::TakesParameter(algorithm, parameter)) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("config field algorithm_parameters.", parameter, " applies only to ",
                                                 absl::StrJoin(moea::AlgorithmsTaking(parameter), ", "),
                                                 ", not to algorithm ", algorithm.name));
}

absl::Status CheckAlgorithmParameters(const AlgorithmParameters& p, const moea::AlgorithmEntry& algorithm) {
  const std::string prefix = "algorithm_parameters.";
  RETURN_IF_ERROR(
      CheckProbability(prefix + "crossover_probability", p.has_crossover_probability(), p.crossover_probability()));
  RETURN_IF_ERROR(
      CheckProbability(prefix + "mutation_probability", p.has_mutation_probability(), p.mutation_probability()));
  RETURN_IF_ERROR(CheckDistributionIndex(prefix + "crossover_distribution_index",
                                         p.has_crossover_distribution_index(), p.crossover_distribution_index()));
  RETURN_IF_ERROR(CheckDistributionIndex(prefix + "mutation_distribution_index",
                                         p.has_mutation_distribution_index(), p.mutation_distribution_index()));
  RETURN_IF_ERROR(CheckApplies("neighbourhood_size", p.has_neighbourhood_size(), algorithm));
  if (p.has_neighbourhood_size() && p.neighbourhood_size() < 2) {
    return FieldError(prefix + "neighbourhood_size", absl::StrCat(p.neighbourhood_size()), "an integer >= 2");
  }
  RETURN_IF_ERROR(CheckApplies("neighbourhood_probability", p.has_neighbourhood_probability(), algorithm));
  RETURN_IF_ERROR(CheckProbability(prefix + "neighbourhood_probability", p.has_neighbourhood_probability(),
                                   p.neighbourhood_probability()));
  RETURN_IF_ERROR(CheckApplies("max_replacements", p.has_max_replacements(), algorithm));
  if (p.has_max_replacements() && p.max_replacements() < 0) {
    return FieldError(prefix + "max_replacements", absl::StrCat(p.max_replacements()),
                      "an integer >= 0 (0 = unlimited)");
  }
  RETURN_IF_ERROR(CheckApplies("hype_samples", p.has_hype_samples(), algorithm));
  // Every environmental selection draws this many points: bounded so that a generation ends.
  if (p.has_hype_samples() && (p.hype_samples() < 1 || p.hype_samples() > 10'000'000)) {
    return FieldError(prefix + "hype_samples", absl::StrCat(p.hype_samples()), "an integer in [1, 10000000]");
  }
  return absl::OkStatus();
}

// algorithm (a registry name) and its algorithm_parameters.
absl::Status ResolveAlgorithm(const ExperimentConfig& config, ExperimentSettings& settings) {
  settings.algorithm = config.has_algorithm() ? config.algorithm() : kDefaultAlgorithm;
  const moea::AlgorithmEntry* algorithm = moea::FindAlgorithm(settings.algorithm);
  if (algorithm == nullptr) {
    return FieldError("algorithm", Quoted(settings.algorithm),
                      absl::StrCat("one of ", absl::StrJoin(moea::AlgorithmNames(), ", ")));
  }
  RETURN_IF_ERROR(CheckAlgorithmParameters(config.algorithm_parameters(), *algorithm));
  settings.algorithm_parameters = config.algorithm_parameters();
  return absl::OkStatus();
}

// population, evaluations, episodes_per_evaluation, seed and test_seeds.
absl::Status ResolveBudget(const ExperimentConfig& config, ExperimentSettings& settings) {
  ASSIGN_OR_RETURN(settings.population, IntInRange("population", config.has_population(), config.population(),
                                                   kDefaultPopulation, 2, kMaxPopulation));
  settings.evaluations = config.has_evaluations() ? config.evaluations() : kDefaultEvaluations;
  if (settings.evaluations < settings.population) {
    return FieldError("evaluations", absl::StrCat(settings.evaluations),
                      absl::StrCat("at least the population (", settings.population,
                                   "), the cost of the initial generation"));
  }
  ASSIGN_OR_RETURN(settings.episodes_per_evaluation,
                   IntInRange("episodes_per_evaluation", config.has_episodes_per_evaluation(),
                              config.episodes_per_evaluation(), kDefaultEpisodesPerEvaluation, 1, kMaxEpisodes));
  settings.seed = config.has_seed() ? config.seed() : 0;
  ASSIGN_OR_RETURN(settings.test_seeds, IntInRange("test_seeds", config.has_test_seeds(), config.test_seeds(),
                                                   kDefaultTestSeeds, 1, kMaxTestSeeds));
  return absl::OkStatus();
}

absl::StatusOr<highway::EnvConfig> ResolveEnv(const ExperimentConfig& config, std::string& preset) {
  preset = config.has_env_preset() ? config.env_preset() : kDefaultEnvPreset;
  const random::Result<highway::EnvConfig> base = highway::PresetConfig(preset);
  if (!base.ok()) {
    return FieldError("env_preset", Quoted(preset), "highway-v0 or highway-fast-v0");
  }
  if (!config.has_env_config()) return base.value();
  std::string text;
  if (google::protobuf::util::Status s = google::protobuf::util::MessageToJsonString(config.env_config(), &text);
      !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("config field env_config: ", ProtobufMessage(s)));
  }
  ASSIGN_OR_RETURN(const nlohmann::json dict, io::ParseJson(text, "config field env_config"));
  absl::StatusOr<highway::EnvConfig> env = scenario::ParseEnvConfig(dict, base.value());
  if (!env.ok()) return absl::InvalidArgumentError(absl::StrCat("config field env_config: ", env.status().message()));
  return env;
}

// policy: hidden layer widths and activation; the input and output sizes follow `env`.
absl::StatusOr<policy::PolicyArchitecture> ResolveArchitecture(const neuroaction::proto::PolicyConfig& config,
                                                               const highway::EnvConfig& env) {
  std::vector<int> hidden_sizes(config.hidden_sizes().begin(), config.hidden_sizes().end());
  if (hidden_sizes.empty()) hidden_sizes = policy::PolicyArchitecture{}.hidden_sizes;
  if (hidden_sizes.size() > static_cast<size_t>(kMaxHiddenLayers)) {
    return FieldError("policy.hidden_sizes", absl::StrCat(hidden_sizes.size(), " layers"),
                      absl::StrCat("at most ", kMaxHiddenLayers, " hidden layers"));
  }
  for (size_t i = 0; i < hidden_sizes.size(); ++i) {
    if (hidden_sizes[i] < 1 || hidden_sizes[i] > 4096) {
      return FieldError(absl::StrCat("policy.hidden_sizes[", i, "]"), absl::StrCat(hidden_sizes[i]),
                        "a layer width in [1, 4096]");
    }
  }
  const std::string activation_name = config.has_activation() ? config.activation() : "tanh";
  absl::StatusOr<policy::Activation> activation = policy::ParseActivation(activation_name);
  if (!activation.ok()) {
    return FieldError("policy.activation", Quoted(activation_name), "\"tanh\" or \"relu\"");
  }
  absl::StatusOr<policy::PolicyArchitecture> architecture = problem::ArchitectureFor(env, hidden_sizes, *activation);
  if (!architecture.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("config field policy: ", architecture.status().message()));
  }
  return architecture;
}

// bounds: finite, lower < upper, default [-1, 1].
absl::Status ResolveBounds(const neuroaction::proto::BoundsConfig& config, ExperimentSettings& settings) {
  settings.lower_bound = config.has_lower() ? config.lower() : -1.0;
  settings.upper_bound = config.has_upper() ? config.upper() : 1.0;
  if (!std::isfinite(settings.lower_bound)) {
    return FieldError("bounds.lower", metrics::FormatNumber(settings.lower_bound), "a finite number");
  }
  if (!std::isfinite(settings.upper_bound) || !(settings.upper_bound > settings.lower_bound)) {
    return FieldError("bounds.upper", metrics::FormatNumber(settings.upper_bound),
                      absl::StrCat("a finite number above bounds.lower (", metrics::FormatNumber(settings.lower_bound),
                                   ")"));
  }
  return absl::OkStatus();
}

absl::StatusOr<problem::ObjectiveScaling> ResolveScaling(const ExperimentConfig& config) {
  const std::string scaling_name = config.has_objective_scaling() ? config.objective_scaling() : "raw";
  absl::StatusOr<problem::ObjectiveScaling> scaling = problem::ParseObjectiveScaling(scaling_name);
  if (!scaling.ok()) {
    return FieldError("objective_scaling", Quoted(scaling_name), "\"raw\" or \"weighted\"");
  }
  return scaling;
}

// noise_handling: "none" (absent), "reevaluate" or "average".
absl::StatusOr<NoiseHandling> ResolveNoiseHandling(const ExperimentConfig& config) {
  if (!config.has_noise_handling()) return NoiseHandling::kNone;
  for (NoiseHandling handling : {NoiseHandling::kNone, NoiseHandling::kReevaluate, NoiseHandling::kAverage}) {
    if (config.noise_handling() == NoiseHandlingName(handling)) return handling;
  }
  return FieldError("noise_handling", Quoted(config.noise_handling()), "\"none\", \"reevaluate\" or \"average\"");
}

}  // namespace

const char* NoiseHandlingName(NoiseHandling handling) {
  switch (handling) {
    case NoiseHandling::kReevaluate:
      return "reevaluate";
    case NoiseHandling::kAverage:
      return "average";
    case NoiseHandling::kNone:
      break;
  }
  return "none";
}

absl::StatusOr<ExperimentConfig> ParseExperimentConfig(std::string_view json, std::string_view source) {
  // protobuf's JSON parser has its own, looser rules (it keeps the last of
  // two equal keys); the bounded reader's checks come first.
  if (absl::Status s = io::CheckJson(absl::string_view(json.data(), json.size()),
                                     absl::string_view(source.data(), source.size()));
      !s.ok()) {
    return s;
  }
  ExperimentConfig config;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  if (google::protobuf::util::Status s = google::protobuf::util::JsonStringToMessage(
          google::protobuf::StringPiece(json.data(), json.size()), &config, options);
      !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(source), ": ", ProtobufMessage(s)));
  }
  return config;
}

absl::StatusOr<ExperimentConfig> LoadExperimentConfig(const std::string& path) {
  absl::StatusOr<std::string> text = io::ReadFile(path);
  if (!text.ok()) return text.status();
  return ParseExperimentConfig(*text, path);
}

namespace {

absl::StatusOr<ExperimentSettings> ResolveFields(const ExperimentConfig& config) {
  ExperimentSettings settings;
  RETURN_IF_ERROR(ResolveAlgorithm(config, settings));
  RETURN_IF_ERROR(ResolveBudget(config, settings));
  ASSIGN_OR_RETURN(settings.problem.env, ResolveEnv(config, settings.env_preset));
  ASSIGN_OR_RETURN(settings.problem.architecture, ResolveArchitecture(config.policy(), settings.problem.env));
  settings.problem.stochastic_actions = config.policy().stochastic_actions();
  RETURN_IF_ERROR(ResolveBounds(config.bounds(), settings));
  ASSIGN_OR_RETURN(settings.problem.scaling, ResolveScaling(config));

  const std::string set_name = config.has_objective_set() ? config.objective_set() : "paper";
  absl::StatusOr<problem::ObjectiveSet> set = problem::ParseObjectiveSet(set_name);
  if (!set.ok()) {
    return FieldError("objective_set", Quoted(set_name), "\"paper\", \"collision-constraint\" or \"lane-changes\"");
  }
  settings.objective_set = *set;
  const std::vector<std::string> objective_names = problem::ObjectiveNamesOf(settings.objective_set);
  const int objectives = static_cast<int>(objective_names.size());
  if (config.reference_point_size() == 0) {
    settings.reference_point =
        problem::DefaultObjectiveSetReference(settings.objective_set, settings.problem.scaling, settings.problem.env);
  } else {
    if (config.reference_point_size() != objectives) {
      return FieldError("reference_point", absl::StrCat(config.reference_point_size(), " values"),
                        absl::StrCat(objectives, " values (", absl::StrJoin(objective_names, ", "),
                                     ") or none for the default"));
    }
    settings.reference_point.resize(objectives);
    for (int k = 0; k < objectives; ++k) {
      if (!std::isfinite(config.reference_point(k))) {
        return FieldError(absl::StrCat("reference_point[", k, "]"), metrics::FormatNumber(config.reference_point(k)),
                          "a finite number");
      }
      settings.reference_point[k] = config.reference_point(k);
    }
  }
  ASSIGN_OR_RETURN(settings.noise_handling, ResolveNoiseHandling(config));
  RETURN_IF_ERROR(problem::ValidateProblemSpec(settings.problem));
  return settings;
}

// FieldError's "config field <field> = " becomes "--<field>=" for a value a
// flag gave.
absl::Status NameFlags(const absl::Status& status, const ExperimentOverrides& overrides) {
  const std::pair<const char*, bool> flags[] = {{"algorithm", overrides.algorithm.has_value()},
                                                {"evaluations", overrides.evaluations.has_value()},
                                                {"population", overrides.population.has_value()}};
  for (const auto& [field, given] : flags) {
    const std::string prefix = absl::StrCat("config field ", field, " = ");
    if (given && absl::StartsWith(status.message(), prefix)) {
      return absl::Status(status.code(), absl::StrCat("--", field, "=", status.message().substr(prefix.size())));
    }
  }
  return status;
}

}  // namespace

absl::StatusOr<ExperimentSettings> ResolveExperimentConfig(const ExperimentConfig& config,
                                                           const ExperimentOverrides& overrides) {
  ExperimentConfig merged = config;
  if (overrides.algorithm) merged.set_algorithm(*overrides.algorithm);
  if (overrides.seed) merged.set_seed(*overrides.seed);
  if (overrides.evaluations) merged.set_evaluations(*overrides.evaluations);
  if (overrides.population) merged.set_population(*overrides.population);
  absl::StatusOr<ExperimentSettings> settings = ResolveFields(merged);
  if (!settings.ok()) return NameFlags(settings.status(), overrides);
  return settings;
}

absl::Status CheckRunMemory(const ExperimentSettings& settings, int threads, const std::string& population_name) {
  const policy::PolicyArchitecture& architecture = settings.problem.architecture;
  const int64_t dimension = policy::ParameterCount(architecture);
  const moea::MemoryEstimate algorithm =
      moea::PopulationRunMemory(settings.population, dimension, problem::kObjectiveCount);
  // The batch handed to the evaluator and the saved algorithm state (its
  // protobuf and serialised bytes): three more population matrices, four
  // when the batch also re-evaluates the population.
  const int copies = settings.noise_handling == NoiseHandling::kNone ? 3 : 4;
  const double loop = copies * settings.population * static_cast<double>(dimension) * 8;
  // Per thread: the decoded float32 policy, its widest activations, an Env
  // (vehicles and observation).
  int widest = architecture.observation_size;
  for (int width : architecture.hidden_sizes) widest = std::max(widest, width);
  const highway::EnvConfig& env = settings.problem.env;
  const double per_thread = static_cast<double>(dimension) * 4 + 2.0 * widest * 4 +
                            (env.vehicles_count + 1) * 512.0 + static_cast<double>(architecture.observation_size) * 4;
  const double threads_bytes = threads * per_thread;
  return io::CheckMemoryEstimate(
      absl::StrCat(population_name, " ", settings.population, " x dimension ", dimension, " (policy ",
                   policy::DescribeArchitecture(architecture), ") on ", threads, threads == 1 ? " thread" : " threads"),
      algorithm.bytes + loop + threads_bytes,
      absl::StrCat(algorithm.breakdown, "; the loop's batch and saved state: ", copies, " x ", settings.population, " x ",
                   dimension, " x 8 bytes = ", io::FormatBytes(loop), "; ", threads, " x (policy, activations, Env) = ",
                   io::FormatBytes(threads_bytes)));
}

absl::StatusOr<ExperimentConfig> ResolvedConfig(const ExperimentSettings& settings) {
  ExperimentConfig config;
  config.set_algorithm(settings.algorithm);
  *config.mutable_algorithm_parameters() = settings.algorithm_parameters;
  config.set_population(settings.population);
  config.set_evaluations(settings.evaluations);
  config.set_episodes_per_evaluation(settings.episodes_per_evaluation);
  config.set_seed(settings.seed);
  config.set_test_seeds(settings.test_seeds);
  config.set_env_preset(settings.env_preset);
  const std::string env_json = scenario::EnvConfigToJson(settings.problem.env).dump();
  if (google::protobuf::util::Status s =
          google::protobuf::util::JsonStringToMessage(env_json, config.mutable_env_config());
      !s.ok()) {
    return absl::InternalError(absl::StrCat("env config as a protobuf Struct: ", ProtobufMessage(s)));
  }
  neuroaction::proto::PolicyConfig* policy_config = config.mutable_policy();
  for (int width : settings.problem.architecture.hidden_sizes) policy_config->add_hidden_sizes(width);
  policy_config->set_activation(policy::ActivationName(settings.problem.architecture.activation));
  policy_config->set_stochastic_actions(settings.problem.stochastic_actions);
  config.mutable_bounds()->set_lower(settings.lower_bound);
  config.mutable_bounds()->set_upper(settings.upper_bound);
  config.set_objective_scaling(problem::ObjectiveScalingName(settings.problem.scaling));
  for (Eigen::Index k = 0; k < settings.reference_point.size(); ++k) {
    config.add_reference_point(settings.reference_point[k]);
  }
  // Absent means the paper's set, so the paper's resolved configs (and the
  // runs stored with them) stay as they were.
  if (settings.objective_set != problem::ObjectiveSet::kPaper) {
    config.set_objective_set(problem::ObjectiveSetName(settings.objective_set));
  }
  // Likewise absent for the paper's protocol.
  if (settings.noise_handling != NoiseHandling::kNone) {
    config.set_noise_handling(NoiseHandlingName(settings.noise_handling));
  }
  return config;
}

absl::StatusOr<nlohmann::json> ConfigToJson(const ExperimentConfig& config) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string text;
  if (google::protobuf::util::Status s = google::protobuf::util::MessageToJsonString(config, &text, options);
      !s.ok()) {
    return absl::InternalError(absl::StrCat("experiment config as JSON: ", ProtobufMessage(s)));
  }
  nlohmann::json document = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) return absl::InternalError("experiment config as JSON: protobuf wrote invalid JSON");
  if (config.has_seed()) document["seed"] = config.seed();
  return document;
}

absl::StatusOr<nlohmann::json> ResolvedConfigJson(const ExperimentSettings& settings) {
  ASSIGN_OR_RETURN(const ExperimentConfig config, ResolvedConfig(settings));
  return ConfigToJson(config);
}

}  // namespace neuroaction::coordinator
