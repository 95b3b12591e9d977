#include "coordinator/suite_config.h"

#include <filesystem>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/io/file.h"
#include "common/io/json_reader.h"
#include "common/moea/algorithm_registry.h"
#include "common/policy/architecture.h"
#include "common/status/status_macros.h"

namespace neuroaction::coordinator {
namespace {

constexpr char kPaperSuite[] = R"({
  "name": "paper",
  "seed": 0,
  "runs": 6,
  "algorithms": ["nsga2", "nsga3", "moead", "moeadd", "hype"],
  "experiment": {},
  "baseline": {}
})";

constexpr char kSmokeSuite[] = R"({
  "name": "smoke",
  "seed": 0,
  "runs": 2,
  "algorithms": ["nsga2", "moead"],
  "experiment": {"population": 8, "evaluations": 24, "test_seeds": 4},
  "baseline": {"weight_vectors": 3, "batch_episodes": 4}
})";

constexpr char kLargeSuite[] = R"({
  "name": "large",
  "seed": 0,
  "runs": 6,
  "algorithms": ["nsga2", "nsga3", "moead", "moeadd", "hype"],
  "experiment": {"evaluations": 100000},
  "baseline": {}
})";

// Errors carry "<source>: <where>: <what>".
class Context {
 public:
  explicit Context(std::string prefix) : prefix_(std::move(prefix)) {}
  absl::Status Error(absl::string_view message) const {
    return absl::InvalidArgumentError(absl::StrCat(prefix_, ": ", message));
  }
  Context At(std::string_view where) const { return Context(absl::StrCat(prefix_, ": ", std::string(where))); }

 private:
  std::string prefix_;
};

absl::Status CheckKeys(const nlohmann::json& object, const std::set<std::string>& allowed, const Context& context) {
  for (const auto& [key, value] : object.items()) {
    if (!allowed.count(key)) {
      return context.Error(absl::StrCat("unknown key \"", key, "\" (expected one of ",
                                        absl::StrJoin(allowed, ", "), ")"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<int64_t> Integer(const nlohmann::json& object, const std::string& key, int64_t fallback, int64_t low,
                                int64_t high, const Context& context) {
  if (!object.contains(key)) return fallback;
  const nlohmann::json& value = object[key];
  if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<uint64_t>() > uint64_t{INT64_MAX})) {
    return context.Error(absl::StrCat(key, " = ", value.dump(), ": expected an integer in [", low, ", ", high, "]"));
  }
  const int64_t number = value.get<int64_t>();
  if (number < low || number > high) {
    return context.Error(absl::StrCat(key, " = ", number, ": expected an integer in [", low, ", ", high, "]"));
  }
  return number;
}

absl::StatusOr<double> Number(const nlohmann::json& object, const std::string& key, double fallback,
                              const Context& context) {
  if (!object.contains(key)) return fallback;
  if (!object[key].is_number()) return context.Error(absl::StrCat(key, " = ", object[key].dump(), ": expected a number"));
  return object[key].get<double>();
}

absl::Status CheckSuiteOwnsKeys(const nlohmann::json& config, const Context& context) {
  for (const char* key : {"algorithm", "seed"}) {
    if (config.contains(key)) {
      return context.Error(absl::StrCat("\"", key, "\" is set by the suite (per algorithm and run), not here"));
    }
  }
  return absl::OkStatus();
}

// Resolves `base` merged with `patch`, with `algorithm` and the suite seed.
absl::StatusOr<ExperimentSettings> ResolveRun(const nlohmann::json& base, const nlohmann::json& patch,
                                              const std::string& algorithm, uint64_t seed, const Context& context) {
  nlohmann::json merged = base;
  merged.merge_patch(patch);
  merged["algorithm"] = algorithm;
  merged["seed"] = seed;
  absl::StatusOr<neuroaction::proto::ExperimentConfig> config = ParseExperimentConfig(merged.dump(), "config");
  if (!config.ok()) return context.Error(config.status().message());
  absl::StatusOr<ExperimentSettings> settings = ResolveExperimentConfig(*config);
  if (!settings.ok()) return context.Error(settings.status().message());
  if (absl::Status s = CheckRunMemory(*settings, /*threads=*/1); !s.ok()) return context.Error(s.message());
  return settings;
}

absl::StatusOr<SuiteAlgorithm> ParseAlgorithm(const nlohmann::json& entry, const Suite& suite,
                                              const Context& context) {
  SuiteAlgorithm algorithm;
  algorithm.config = nlohmann::json::object();
  if (entry.is_string()) {
    algorithm.algorithm = entry.get<std::string>();
  } else if (entry.is_object()) {
    RETURN_IF_ERROR(CheckKeys(entry, {"name", "algorithm", "config"}, context));
    if (!entry.contains("algorithm") || !entry["algorithm"].is_string()) {
      return context.Error("expected \"algorithm\": one of nsga2, nsga3, moead, moeadd, hype");
    }
    algorithm.algorithm = entry["algorithm"].get<std::string>();
    if (entry.contains("config")) {
      if (!entry["config"].is_object()) return context.Error("config: expected a JSON object");
      algorithm.config = entry["config"];
    }
    if (entry.contains("name")) {
      if (!entry["name"].is_string()) return context.Error("name: expected a string");
      algorithm.name = entry["name"].get<std::string>();
    }
  } else {
    return context.Error(absl::StrCat("expected an algorithm name or object, not ", entry.dump()));
  }
  if (algorithm.name.empty()) algorithm.name = algorithm.algorithm;
  if (moea::FindAlgorithm(algorithm.algorithm) == nullptr) {
    return context.Error(absl::StrCat("unknown algorithm \"", algorithm.algorithm, "\" (expected one of ",
                                      absl::StrJoin(moea::AlgorithmNames(), ", "), ")"));
  }
  // The name is a directory: one path component of safe characters.
  const bool safe = !algorithm.name.empty() && algorithm.name != "." && algorithm.name != ".." &&
                    algorithm.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                        std::string::npos;
  if (!safe) {
    return context.Error(absl::StrCat("name \"", algorithm.name, "\": expected letters, digits, '.', '_' or '-'"));
  }
  RETURN_IF_ERROR(CheckSuiteOwnsKeys(algorithm.config, context.At("config")));
  ASSIGN_OR_RETURN(algorithm.settings,
                   ResolveRun(suite.experiment, algorithm.config, algorithm.algorithm, suite.seed, context));
  return algorithm;
}

absl::StatusOr<SuiteBaseline> ParseBaseline(const nlohmann::json& block, const Suite& suite, const Context& context) {
  if (!block.is_object()) return context.Error("expected a JSON object of MORL-PG settings");
  RETURN_IF_ERROR(CheckKeys(block,
                            {"method", "weight_vectors", "episode_budget", "batch_episodes", "learning_rate",
                             "adam_beta1", "adam_beta2", "adam_epsilon", "discount", "hidden_sizes", "activation"},
                            context));
  if (block.contains("method") && block["method"] != baseline::kMorlPgName) {
    return context.Error(absl::StrCat("method = ", block["method"].dump(), ": expected \"morl-pg\""));
  }
  SuiteBaseline result;
  baseline::MorlPgSettings& morl_pg = result.morl_pg;
  const ExperimentSettings& comparison = suite.experiment_settings;
  const int64_t equal_cost = int64_t{comparison.evaluations} * comparison.episodes_per_evaluation;
  ASSIGN_OR_RETURN(const int64_t weights, Integer(block, "weight_vectors", morl_pg.weight_vectors, 1, 10000, context));
  ASSIGN_OR_RETURN(morl_pg.episode_budget, Integer(block, "episode_budget", equal_cost, 1, int64_t{1} << 40, context));
  ASSIGN_OR_RETURN(const int64_t batch, Integer(block, "batch_episodes", morl_pg.batch_episodes, 1, 100000, context));
  morl_pg.weight_vectors = static_cast<int>(weights);
  morl_pg.batch_episodes = static_cast<int>(batch);
  morl_pg.scoring_episodes = comparison.episodes_per_evaluation;
  baseline::AdamSettings& adam = morl_pg.reinforce.adam;
  for (auto [key, target] : {std::pair{"learning_rate", &adam.learning_rate}, std::pair{"adam_beta1", &adam.beta1},
                             std::pair{"adam_beta2", &adam.beta2}, std::pair{"adam_epsilon", &adam.epsilon},
                             std::pair{"discount", &morl_pg.reinforce.discount}}) {
    ASSIGN_OR_RETURN(*target, Number(block, key, *target, context));
  }
  if (block.contains("hidden_sizes")) {
    const nlohmann::json& sizes = block["hidden_sizes"];
    if (!sizes.is_array()) return context.Error("hidden_sizes: expected an array of layer widths");
    result.network.hidden_sizes.clear();
    for (const nlohmann::json& width : sizes) {
      if (!width.is_number_integer() || width.get<int64_t>() < 1 || width.get<int64_t>() > 4096) {
        return context.Error(absl::StrCat("hidden_sizes: ", width.dump(), " is not a layer width in [1, 4096]"));
      }
      result.network.hidden_sizes.push_back(width.get<int>());
    }
  }
  if (block.contains("activation")) {
    absl::StatusOr<policy::Activation> activation =
        block["activation"].is_string() ? policy::ParseActivation(block["activation"].get<std::string>())
                                        : absl::InvalidArgumentError("not a string");
    if (!activation.ok()) {
      return context.Error(absl::StrCat("activation = ", block["activation"].dump(), ": expected \"relu\" or \"tanh\""));
    }
    result.network.activation = *activation;
  }
  absl::StatusOr<ExperimentSettings> settings = MorlPgRunSettings(comparison, morl_pg, result.network);
  if (!settings.ok()) return context.Error(settings.status().message());
  result.settings = *std::move(settings);
  if (absl::StatusOr<baseline::MorlPgBudget> plan =
          baseline::PlanMorlPgBudget(morl_pg, result.settings.population);
      !plan.ok()) {
    return context.Error(plan.status().message());
  }
  return result;
}

nlohmann::json WithoutSuiteKeys(nlohmann::json config) {
  config.erase("algorithm");
  config.erase("seed");
  return config;
}

}  // namespace

uint64_t SuiteRunSeed(const Suite& suite, int run) { return suite.seed + static_cast<uint64_t>(run); }

ExperimentSettings ForRun(const ExperimentSettings& settings, const Suite& suite, int run) {
  ExperimentSettings copy = settings;
  copy.seed = SuiteRunSeed(suite, run);
  return copy;
}

absl::StatusOr<Suite> ParseSuite(std::string_view json, std::string_view source, std::string_view default_name) {
  const Context context{std::string(source)};
  ASSIGN_OR_RETURN(const nlohmann::json document, io::ParseJson(absl::string_view(json.data(), json.size()),
                                                                 absl::string_view(source.data(), source.size())));
  if (!document.is_object()) return context.Error("expected a JSON object");
  RETURN_IF_ERROR(CheckKeys(document, {"name", "seed", "runs", "algorithms", "experiment", "baseline"}, context));
  Suite suite;
  suite.name = std::string(default_name);
  if (document.contains("name")) {
    if (!document["name"].is_string()) return context.Error("name: expected a string");
    suite.name = document["name"].get<std::string>();
  }
  if (document.contains("seed")) {
    if (!document["seed"].is_number_unsigned() && !(document["seed"].is_number_integer() && document["seed"] >= 0)) {
      return context.Error(absl::StrCat("seed = ", document["seed"].dump(), ": expected an integer in [0, 2^64)"));
    }
    suite.seed = document["seed"].get<uint64_t>();
  }
  ASSIGN_OR_RETURN(const int64_t runs, Integer(document, "runs", -1, 1, kMaxSuiteRuns, context));
  if (runs < 0) return context.Error("runs: required (runs per algorithm, 1..1000)");
  suite.runs = static_cast<int>(runs);

  suite.experiment = nlohmann::json::object();
  if (document.contains("experiment")) {
    if (!document["experiment"].is_object()) return context.Error("experiment: expected a JSON object");
    suite.experiment = document["experiment"];
  }
  RETURN_IF_ERROR(CheckSuiteOwnsKeys(suite.experiment, context.At("experiment")));
  ASSIGN_OR_RETURN(suite.experiment_settings, ResolveRun(suite.experiment, nlohmann::json::object(), kDefaultAlgorithm,
                                                         suite.seed, context.At("experiment")));

  if (!document.contains("algorithms") || !document["algorithms"].is_array() || document["algorithms"].empty()) {
    return context.Error("algorithms: expected a non-empty array");
  }
  std::set<std::string> names;
  for (size_t i = 0; i < document["algorithms"].size(); ++i) {
    const Context at = context.At(absl::StrCat("algorithms[", i, "]"));
    ASSIGN_OR_RETURN(SuiteAlgorithm algorithm, ParseAlgorithm(document["algorithms"][i], suite, at));
    if (!names.insert(algorithm.name).second) {
      return at.Error(absl::StrCat("name \"", algorithm.name, "\" is used twice (runs/<name> must be unique)"));
    }
    suite.algorithms.push_back(std::move(algorithm));
  }
  if (document.contains("baseline") && !document["baseline"].is_null()) {
    ASSIGN_OR_RETURN(suite.baseline, ParseBaseline(document["baseline"], suite, context.At("baseline")));
  }
  return suite;
}

std::optional<std::string> BuiltinSuiteJson(std::string_view name) {
  if (name == "paper") return std::string(kPaperSuite);
  if (name == "smoke") return std::string(kSmokeSuite);
  if (name == "large") return std::string(kLargeSuite);
  return std::nullopt;
}

absl::StatusOr<Suite> LoadSuite(const std::string& spec) {
  if (std::optional<std::string> builtin = BuiltinSuiteJson(spec)) return ParseSuite(*builtin, spec, spec);
  if (!std::filesystem::exists(spec)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--suite ", spec, ": neither a built-in suite (paper, smoke, large) nor an existing file"));
  }
  ASSIGN_OR_RETURN(const std::string text, io::ReadFile(spec));
  return ParseSuite(text, spec, std::filesystem::path(spec).stem().string());
}

absl::StatusOr<nlohmann::ordered_json> ResolvedSuiteJson(const Suite& suite) {
  nlohmann::ordered_json algorithms = nlohmann::ordered_json::array();
  for (const SuiteAlgorithm& algorithm : suite.algorithms) {
    ASSIGN_OR_RETURN(const nlohmann::json config, ResolvedConfigJson(algorithm.settings));
    algorithms.push_back(
        {{"name", algorithm.name}, {"algorithm", algorithm.algorithm}, {"config", WithoutSuiteKeys(config)}});
  }
  ASSIGN_OR_RETURN(const nlohmann::json experiment, ResolvedConfigJson(suite.experiment_settings));
  nlohmann::ordered_json document = {
      {"name", suite.name},
      {"seed", suite.seed},
      {"runs", suite.runs},
      {"algorithms", algorithms},
      {"experiment", WithoutSuiteKeys(experiment)},
  };
  if (suite.baseline) {
    nlohmann::ordered_json block = {{"method", baseline::kMorlPgName}};
    const nlohmann::ordered_json settings = MorlPgSettingsJson(suite.baseline->morl_pg, suite.baseline->network);
    for (const auto& [key, value] : settings.items()) block[key] = value;
    document["baseline"] = block;
  }
  return document;
}

}  // namespace neuroaction::coordinator
