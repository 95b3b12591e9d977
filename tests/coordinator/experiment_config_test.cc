#include "coordinator/experiment_config.h"

#include <string>

#include "common/policy/architecture.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

using neuroaction::proto::ExperimentConfig;

absl::StatusOr<ExperimentSettings> Resolve(const std::string& json) {
  absl::StatusOr<ExperimentConfig> config = ParseExperimentConfig(json, "test.json");
  if (!config.ok()) return config.status();
  return ResolveExperimentConfig(*config);
}

// The error's message, or "" when there was none.
std::string ErrorOf(const std::string& json) {
  absl::StatusOr<ExperimentSettings> settings = Resolve(json);
  return settings.ok() ? "" : std::string(settings.status().message());
}

TEST(ExperimentConfigTest, DefaultsAreThePapersSettings) {
  const ExperimentSettings s = Resolve("{}").value();
  EXPECT_EQ(s.algorithm, "nsga2");
  EXPECT_EQ(s.population, 50);
  EXPECT_EQ(s.evaluations, 1000);
  EXPECT_EQ(s.episodes_per_evaluation, 2);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.test_seeds, 100);
  EXPECT_EQ(s.env_preset, "highway-v0");
  EXPECT_EQ(s.problem.env.lanes_count, 4);
  EXPECT_EQ(s.problem.env.vehicles_count, 50);
  EXPECT_EQ(s.problem.env.duration, 40);
  EXPECT_EQ(policy::DescribeArchitecture(s.problem.architecture), "25 -> 32 tanh -> 32 tanh -> 5");
  EXPECT_EQ(policy::ParameterCount(s.problem.architecture), 2053);
  EXPECT_FALSE(s.problem.stochastic_actions);
  EXPECT_EQ(s.problem.scaling, problem::ObjectiveScaling::kRaw);
  EXPECT_EQ(s.reference_point, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(s.lower_bound, -1.0);
  EXPECT_EQ(s.upper_bound, 1.0);
}

TEST(ExperimentConfigTest, FieldsAreRead) {
  const ExperimentSettings s = Resolve(R"({
    "algorithm": "moead", "population": 12, "evaluations": 60, "episodes_per_evaluation": 3,
    "seed": 9, "test_seeds": 7, "env_preset": "highway-fast-v0",
    "env_config": {"lanes_count": 3, "vehicles_count": 20, "collision_reward": -2},
    "policy": {"hidden_sizes": [16], "activation": "relu", "stochastic_actions": true},
    "bounds": {"lower": -2, "upper": 3}, "objective_scaling": "weighted",
    "algorithm_parameters": {"neighbourhood_size": 5, "crossover_distribution_index": 15}
  })").value();
  EXPECT_EQ(s.algorithm, "moead");
  EXPECT_EQ(s.population, 12);
  EXPECT_EQ(s.evaluations, 60);
  EXPECT_EQ(s.episodes_per_evaluation, 3);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.test_seeds, 7);
  EXPECT_EQ(s.problem.env.lanes_count, 3);
  EXPECT_EQ(s.problem.env.vehicles_count, 20);
  EXPECT_FALSE(s.problem.env.other_vehicles_check_collisions);  // from highway-fast-v0
  EXPECT_EQ(policy::DescribeArchitecture(s.problem.architecture), "25 -> 16 relu -> 5");
  EXPECT_TRUE(s.problem.stochastic_actions);
  EXPECT_EQ(s.lower_bound, -2.0);
  EXPECT_EQ(s.upper_bound, 3.0);
  EXPECT_EQ(s.problem.scaling, problem::ObjectiveScaling::kWeighted);
  // The worst weighted point: collision weight |collision_reward| = 2.
  EXPECT_EQ(s.reference_point, Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(s.algorithm_parameters.neighbourhood_size(), 5);
  EXPECT_EQ(s.algorithm_parameters.crossover_distribution_index(), 15.0);
  EXPECT_FALSE(s.algorithm_parameters.has_mutation_probability());
}

TEST(ExperimentConfigTest, ExplicitReferencePoint) {
  EXPECT_EQ(Resolve(R"({"reference_point": [1, 2, 3]})")->reference_point, Eigen::Vector3d(1, 2, 3));
  EXPECT_NE(ErrorOf(R"({"reference_point": [1, 2]})").find("reference_point"), std::string::npos);
}

TEST(ExperimentConfigTest, ErrorsNameTheField) {
  struct Case {
    const char* json;
    const char* must_mention;
  };
  const Case cases[] = {
      {R"({"populaton": 50})", "populaton"},
      {R"({"policy": {"hidden": [3]}})", "hidden"},
      {R"({"population": 0})", "population"},
      {R"({"population": 1})", "population"},
      {R"({"population": 20, "evaluations": 19})", "evaluations"},
      {R"({"evaluations": 10})", "evaluations"},
      {R"({"algorithm": "nsga4"})", "nsga4"},
      {R"({"algorithm": "nsga4"})", "algorithm"},
      {R"({"episodes_per_evaluation": 0})", "episodes_per_evaluation"},
      {R"({"test_seeds": 0})", "test_seeds"},
      {R"({"env_preset": "merge-v0"})", "env_preset"},
      {R"({"env_config": {"lanes_count": 0}})", "lanes_count"},
      {R"({"env_config": {"lane_count": 3}})", "lane_count"},
      {R"({"policy": {"activation": "sigmoid"}})", "policy.activation"},
      {R"({"policy": {"hidden_sizes": [32, 0]}})", "policy.hidden_sizes[1]"},
      {R"({"bounds": {"lower": 1, "upper": 1}})", "bounds.upper"},
      {R"({"objective_scaling": "scaled"})", "objective_scaling"},
      {R"({"noise_handling": "resample"})",
       R"(config field noise_handling = "resample": expected "none", "reevaluate" or "average")"},
      {R"({"algorithm_parameters": {"crossover_probability": 1.5}})", "crossover_probability"},
      {R"({"algorithm_parameters": {"neighbourhood_size": 5}})", "neighbourhood_size"},
      {R"({"population": "many"})", "population"},
      {R"({"population": 10,)", "test.json"},
      {R"(not json)", "test.json"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.json);
    EXPECT_NE(error, "") << c.json;
    EXPECT_NE(error.find(c.must_mention), std::string::npos) << c.json << " gave: " << error;
  }
}

TEST(ExperimentConfigTest, ResolvedConfigResolvesToItself) {
  for (const char* json : {"{}", R"({"algorithm": "hype", "objective_scaling": "weighted", "seed": 12345678901,
                                     "env_config": {"lanes_count": 3, "initial_lane_id": 1},
                                     "policy": {"hidden_sizes": [8, 8, 8]},
                                     "algorithm_parameters": {"hype_samples": 500}})",
                           R"({"noise_handling": "average"})", R"({"noise_handling": "reevaluate"})"}) {
    const ExperimentSettings first = Resolve(json).value();
    const nlohmann::json written = ResolvedConfigJson(first).value();
    EXPECT_TRUE(written["seed"].is_number_unsigned()) << written.dump();
    absl::StatusOr<ExperimentSettings> again = Resolve(written.dump());
    ASSERT_TRUE(again.ok()) << again.status() << "\n" << written.dump();
    EXPECT_EQ(ResolvedConfigJson(*again).value(), written);
    EXPECT_EQ(ConfigToJson(ResolvedConfig(*again).value()).value(), written);
    EXPECT_EQ(problem::ProblemSpecToJson(again->problem), problem::ProblemSpecToJson(first.problem));
    EXPECT_EQ(again->seed, first.seed);
    EXPECT_EQ(again->noise_handling, first.noise_handling);
  }
  // The paper's protocol writes no noise_handling, so its resolved configs stay as they were.
  EXPECT_FALSE(ResolvedConfigJson(Resolve("{}").value()).value().contains("noise_handling"));
  EXPECT_EQ(Resolve(R"({"noise_handling": "average"})")->noise_handling, NoiseHandling::kAverage);
}

// docs/presets/unseen-traffic.json (docs/benchmarks.md, "Fronts on unseen
// traffic"): a valid config that averages survivors over generations and
// drives no more training episodes than the paper's protocol (1000
// evaluations x 2 episodes), re-evaluations included.
TEST(ExperimentConfigTest, UnseenTrafficPresetKeepsThePaperEpisodeBudget) {
  absl::StatusOr<neuroaction::proto::ExperimentConfig> preset =
      LoadExperimentConfig(NEUROACTION_TEST_DATA_DIR "/../../docs/presets/unseen-traffic.json");
  ASSERT_TRUE(preset.ok()) << preset.status();
  absl::StatusOr<ExperimentSettings> settings = ResolveExperimentConfig(*preset);
  ASSERT_TRUE(settings.ok()) << settings.status();
  EXPECT_EQ(settings->noise_handling, NoiseHandling::kAverage);
  EXPECT_EQ(settings->episodes_per_evaluation, 8);
  EXPECT_LE(static_cast<int64_t>(settings->evaluations) * settings->episodes_per_evaluation,
            static_cast<int64_t>(kDefaultEvaluations) * kDefaultEpisodesPerEvaluation);
}

}  // namespace
}  // namespace neuroaction::coordinator
