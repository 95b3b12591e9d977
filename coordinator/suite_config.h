// The suite file of `neuroaction experiment --suite FILE.json`: a study of
// several algorithms x several runs, plus the MORL-PG baseline, as one JSON
// object (unknown keys are an error):
//   {
//     "name": "paper",             // a label; default: the file's stem
//     "seed": 0,                   // suite seed; run k (0-based) uses seed + k
//     "runs": 6,                   // runs per algorithm, 1..1000
//     "algorithms": ["nsga2", {"name": "nsga2-e4", "algorithm": "nsga2",
//                              "config": {"episodes_per_evaluation": 4}}],
//     "experiment": {...},         // ExperimentConfig for every run (budgets,
//                                  // env preset and config, policy, objectives)
//     "baseline": {...}            // MORL-PG settings; absent = no baseline
//   }
// An algorithm is a name (nsga2, nsga3, moead, moeadd, hype) or an object
// whose "name" labels its directory (default: "algorithm") and whose
// "config" is a JSON merge patch (RFC 7386) over "experiment". Neither may
// set "algorithm" or "seed": the suite does. Run k of every algorithm and of
// the baseline has run seed = suite seed + k (mod 2^64), so run k of all
// methods shares its initial-population draw, training seeds and test seeds,
// and `neuroaction-coordinator --seed <seed + k>` reproduces any one run.
//
// "baseline": {"weight_vectors": 10, "episode_budget": evaluations x
// episodes_per_evaluation of "experiment", "batch_episodes": 10,
// "learning_rate": 0.01, "adam_beta1": 0.9, "adam_beta2": 0.999,
// "adam_epsilon": 1e-8, "discount": 1, "hidden_sizes": [32, 32],
// "activation": "relu"}, every key optional. It is compared with
// "experiment" (morl_pg_run.h).
//
// Built-in suites: "paper" (the five MOEAs x 6 runs at the paper's settings
// plus MORL-PG), "smoke" (nsga2 and moead x 2 runs of 3 small generations, a
// 3-policy baseline; for tests), "large" (the paper's suite at 100,000
// evaluations per run).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "common/baseline/morl_pg.h"
#include "coordinator/experiment_config.h"
#include "coordinator/morl_pg_run.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator {

struct SuiteAlgorithm {
  std::string name;       // directory under runs/
  std::string algorithm;  // MOEA name
  nlohmann::json config;  // merge patch over the suite's experiment (object)
  ExperimentSettings settings;  // resolved, with the suite seed as its seed
};

struct SuiteBaseline {
  baseline::MorlPgSettings morl_pg;  // episode_budget resolved
  MorlPgNetwork network;
  ExperimentSettings settings;  // resolved (MorlPgRunSettings), suite seed
};

struct Suite {
  std::string name;
  uint64_t seed = 0;
  int runs = 0;
  nlohmann::json experiment;  // as given (object)
  ExperimentSettings experiment_settings;  // resolved "experiment", suite seed
  std::vector<SuiteAlgorithm> algorithms;
  std::optional<SuiteBaseline> baseline;
};

inline constexpr int kMaxSuiteRuns = 1000;

// Run k's seed.
uint64_t SuiteRunSeed(const Suite& suite, int run);

// `settings` with its seed set to run k's.
ExperimentSettings ForRun(const ExperimentSettings& settings, const Suite& suite, int run);

// Parses and resolves a suite file's text. InvalidArgument naming `source`
// and the bad key, e.g. "smoke.json: algorithms[1]: unknown algorithm \"nsga4\"".
absl::StatusOr<Suite> ParseSuite(std::string_view json, std::string_view source, std::string_view default_name);

// A built-in suite's JSON text, or nullopt for another name.
std::optional<std::string> BuiltinSuiteJson(std::string_view name);

// `spec` is a built-in suite's name or a path to a suite file.
absl::StatusOr<Suite> LoadSuite(const std::string& spec);

// The resolved suite as a suite file (DIR/suite.json): every key explicit,
// "experiment" fully resolved, each algorithm's "config" its full resolved
// config; parsing it gives the same suite.
absl::StatusOr<nlohmann::ordered_json> ResolvedSuiteJson(const Suite& suite);

}  // namespace neuroaction::coordinator
