#include "coordinator/suite_config.h"

#include <string>

#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

absl::Status ParseError(const std::string& json) { return ParseSuite(json, "s.json", "s").status(); }

TEST(SuiteConfig, PaperSuiteIsTheFiveMoeasTimesSixRunsPlusMorlPgAtEqualCost) {
  const Suite suite = LoadSuite("paper").value();
  EXPECT_EQ(suite.name, "paper");
  EXPECT_EQ(suite.runs, 6);
  ASSERT_EQ(suite.algorithms.size(), 5u);
  const char* names[] = {"nsga2", "nsga3", "moead", "moeadd", "hype"};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(suite.algorithms[i].name, names[i]);
    EXPECT_EQ(suite.algorithms[i].settings.algorithm, names[i]);
    EXPECT_EQ(suite.algorithms[i].settings.population, 50);
    EXPECT_EQ(suite.algorithms[i].settings.evaluations, 1000);
    EXPECT_EQ(suite.algorithms[i].settings.episodes_per_evaluation, 2);
    EXPECT_EQ(suite.algorithms[i].settings.test_seeds, 100);
  }
  ASSERT_TRUE(suite.baseline.has_value());
  EXPECT_EQ(suite.baseline->morl_pg.weight_vectors, 10);
  EXPECT_EQ(suite.baseline->morl_pg.episode_budget, 2000);
  EXPECT_EQ(suite.baseline->settings.population, 10);
  EXPECT_EQ(policy::DescribeArchitecture(suite.baseline->settings.problem.architecture), "25 -> 32 relu -> 32 relu -> 5");

  const Suite large = LoadSuite("large").value();
  EXPECT_EQ(large.algorithms[3].settings.evaluations, 100000);
  EXPECT_EQ(large.baseline->morl_pg.episode_budget, 200000);
}

TEST(SuiteConfig, RunSeedsAreTheSuiteSeedPlusTheRunIndex) {
  const Suite suite = ParseSuite(R"({"seed": 40, "runs": 3, "algorithms": ["hype"]})", "s.json", "s").value();
  EXPECT_EQ(SuiteRunSeed(suite, 0), 40u);
  EXPECT_EQ(SuiteRunSeed(suite, 2), 42u);
  EXPECT_EQ(ForRun(suite.algorithms[0].settings, suite, 2).seed, 42u);
  EXPECT_EQ(suite.name, "s");
  EXPECT_FALSE(suite.baseline.has_value());
}

TEST(SuiteConfig, AlgorithmConfigsArePatchesOverTheExperiment) {
  const Suite suite = ParseSuite(R"({"runs": 1, "experiment": {"evaluations": 200, "test_seeds": 7},
      "algorithms": ["nsga2", {"name": "moead-t10", "algorithm": "moead",
                               "config": {"algorithm_parameters": {"neighbourhood_size": 10}, "test_seeds": 3}}],
      "baseline": {"weight_vectors": 3, "learning_rate": 0.02}})",
                                 "s.json", "s")
                           .value();
  EXPECT_EQ(suite.algorithms[0].settings.test_seeds, 7);
  EXPECT_EQ(suite.algorithms[1].name, "moead-t10");
  EXPECT_EQ(suite.algorithms[1].settings.evaluations, 200);
  EXPECT_EQ(suite.algorithms[1].settings.test_seeds, 3);
  EXPECT_EQ(suite.algorithms[1].settings.algorithm_parameters.neighbourhood_size(), 10);
  EXPECT_EQ(suite.baseline->morl_pg.episode_budget, 400);  // 200 evaluations x 2 episodes
  EXPECT_EQ(suite.baseline->morl_pg.reinforce.adam.learning_rate, 0.02);
  EXPECT_EQ(suite.baseline->settings.test_seeds, 7);
}

// suite.json is itself a suite file that resolves to the same suite.
TEST(SuiteConfig, TheResolvedSuiteParsesToItself) {
  for (const char* name : {"paper", "smoke"}) {
    const Suite suite = LoadSuite(name).value();
    const nlohmann::ordered_json resolved = ResolvedSuiteJson(suite).value();
    const Suite again = ParseSuite(resolved.dump(), "suite.json", "x").value();
    EXPECT_EQ(ResolvedSuiteJson(again).value(), resolved) << name;
    EXPECT_EQ(again.name, name);
  }
}

TEST(SuiteConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(ParseError("[1]").message(), "s.json: expected a JSON object");
  EXPECT_EQ(ParseError(R"({"runs": 2, "algorithms": ["nsga2"], "seeds": 1})").message(),
            "s.json: unknown key \"seeds\" (expected one of algorithms, baseline, experiment, name, runs, seed)");
  EXPECT_EQ(ParseError(R"({"algorithms": ["nsga2"]})").message(), "s.json: runs: required (runs per algorithm, 1..1000)");
  EXPECT_EQ(ParseError(R"({"runs": 0, "algorithms": ["nsga2"]})").message(),
            "s.json: runs = 0: expected an integer in [1, 1000]");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": []})").message(), "s.json: algorithms: expected a non-empty array");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2", "nsga4"]})").message(),
            "s.json: algorithms[1]: unknown algorithm \"nsga4\" (expected one of nsga2, nsga3, moead, moeadd, hype)");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2", "nsga2"]})").message(),
            "s.json: algorithms[1]: name \"nsga2\" is used twice (runs/<name> must be unique)");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": [{"algorithm": "hype", "name": "../x"}]})").message(),
            "s.json: algorithms[0]: name \"../x\": expected letters, digits, '.', '_' or '-'");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2"], "experiment": {"seed": 3}})").message(),
            "s.json: experiment: \"seed\" is set by the suite (per algorithm and run), not here");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2"], "experiment": {"population": 1}})").message(),
            "s.json: experiment: config field population = 1: expected an integer in [2, 100000]");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2"], "baseline": {"batch": 4}})").message(),
            "s.json: baseline: unknown key \"batch\" (expected one of activation, adam_beta1, adam_beta2, "
            "adam_epsilon, batch_episodes, discount, episode_budget, hidden_sizes, learning_rate, method, "
            "weight_vectors)");
  EXPECT_EQ(ParseError(R"({"runs": 1, "algorithms": ["nsga2"], "baseline": {"episode_budget": 25}})").message(),
            "s.json: baseline: MORL-PG episode_budget = 25 leaves no training episode for 10 policies after 20 "
            "scoring episodes; expected at least 30");
  EXPECT_EQ(LoadSuite("no-such-suite.json").status().message(),
            "--suite no-such-suite.json: neither a built-in suite (paper, smoke, large) nor an existing file");
}

}  // namespace
}  // namespace neuroaction::coordinator
