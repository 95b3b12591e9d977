#include "coordinator/morl_pg_run.h"

#include <filesystem>
#include <memory>
#include <string>

#include "common/io/file.h"
#include "common/policy/policy_file.h"
#include "common/problem/local/local_evaluator.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/problem_spec_hash.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_output.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

// A small comparison run: 30 evaluations x 2 episodes = 60 episodes, 5 test seeds.
ExperimentSettings Comparison(uint64_t seed) {
  return ResolveExperimentConfig(
             ParseExperimentConfig(R"({"population": 6, "evaluations": 30, "test_seeds": 5, "seed": )" +
                                       std::to_string(seed) + "}",
                                   "test")
                 .value())
      .value();
}

baseline::MorlPgSettings SmallMorlPg(int64_t budget) {
  baseline::MorlPgSettings morl_pg;
  morl_pg.weight_vectors = 3;
  morl_pg.episode_budget = budget;
  morl_pg.batch_episodes = 5;
  return morl_pg;
}

TEST(MorlPgRunSettings, AreTheComparisonsWithTheBaselinesNetwork) {
  const ExperimentSettings comparison = Comparison(3);
  const ExperimentSettings settings = MorlPgRunSettings(comparison, SmallMorlPg(60), MorlPgNetwork{}).value();
  EXPECT_EQ(settings.algorithm, "morl-pg");
  EXPECT_EQ(policy::DescribeArchitecture(settings.problem.architecture), "25 -> 32 relu -> 32 relu -> 5");
  EXPECT_EQ(settings.population, 3);
  EXPECT_EQ(settings.seed, comparison.seed);
  EXPECT_EQ(settings.test_seeds, comparison.test_seeds);
  EXPECT_EQ(settings.episodes_per_evaluation, comparison.episodes_per_evaluation);
  EXPECT_EQ(settings.reference_point, comparison.reference_point);
}

// The front is scored exactly as an evolutionary front: every member's
// training objectives are EvaluatePolicy on the scoring seeds and its test
// objectives EvaluatePolicy on the run's test seeds, bit for bit; the sample
// cost recorded is the planned one and within the comparison's budget.
TEST(RunMorlPg, ScoresItsFrontLikeAnEvolutionaryRunAtEqualSampleCost) {
  const ExperimentSettings comparison = Comparison(3);
  const int64_t budget = int64_t{comparison.evaluations} * comparison.episodes_per_evaluation;
  const baseline::MorlPgSettings morl_pg = SmallMorlPg(budget);
  const ExperimentSettings settings = MorlPgRunSettings(comparison, morl_pg, MorlPgNetwork{}).value();
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  const MorlPgRun run = RunMorlPg(settings, morl_pg, *evaluator, 2).value();
  const ExperimentResult& result = run.result;

  // 60 episodes: 3 x 2 scoring, 3 x 18 training in batches of 5, 5, 5, 3.
  EXPECT_EQ(run.budget.updates, 4);
  EXPECT_EQ(result.training_episodes, 60);
  EXPECT_EQ(result.evaluations, 30);
  ASSERT_EQ(result.history.size(), 5u);
  EXPECT_EQ(result.history.back().evaluations, 30);
  EXPECT_EQ(result.history.back().hypervolume, result.hv_train);
  EXPECT_EQ(result.history[3].evaluations, 27);  // 54 training episodes / E

  const std::vector<uint64_t> scoring = problem::TrainingSeeds(3, 5, 2);
  EXPECT_EQ(result.history.back().episode_seeds, scoring);
  EXPECT_EQ(result.test_seeds, problem::TestSeeds(3, 5));
  ASSERT_FALSE(result.front.empty());
  ASSERT_EQ(run.front_learners.size(), result.front.size());
  for (const FrontPolicy& member : result.front) {
    const std::span<const double> x(member.decision.data(), static_cast<size_t>(member.decision.size()));
    EXPECT_EQ(problem::EvaluatePolicy(settings.problem, x, scoring).value().objectives, member.train_objectives);
    EXPECT_EQ(problem::EvaluatePolicy(settings.problem, x, result.test_seeds).value().objectives,
              member.test_objectives);
  }

  // The same files as an evolutionary run, policies exported with the ReLU
  // architecture, the baseline's record in summary.json.
  const std::string directory = ::testing::TempDir() + "/morl_pg_run_test";
  std::filesystem::remove_all(directory);
  ASSERT_TRUE(WriteExperimentOutput(settings, result, directory, MorlPgSummary(morl_pg, MorlPgNetwork{}, run)).ok());
  const policy::MlpPolicy exported = policy::ReadPolicyFile(directory + "/policies/0.safetensors").value();
  EXPECT_EQ(exported.architecture(), settings.problem.architecture);
  const nlohmann::json summary = nlohmann::json::parse(io::ReadFile(directory + "/summary.json").value());
  EXPECT_EQ(summary["algorithm"], "morl-pg");
  EXPECT_EQ(summary["training_episodes"], 60);
  EXPECT_EQ(summary["baseline"]["total_episodes"], 60);
  EXPECT_EQ(summary["baseline"]["training_episodes"], 54);
  EXPECT_EQ(summary["baseline"]["weights"].size(), 3u);
  EXPECT_EQ(summary["baseline"]["front_weights"].size(), result.front.size());
  EXPECT_EQ(summary["config"]["policy"]["activation"], "relu");
  std::filesystem::remove_all(directory);
}

TEST(RunMorlPg, RejectsAnEvaluatorForAnotherProblem) {
  const ExperimentSettings comparison = Comparison(3);
  const baseline::MorlPgSettings morl_pg = SmallMorlPg(60);
  const ExperimentSettings settings = MorlPgRunSettings(comparison, morl_pg, MorlPgNetwork{}).value();
  std::unique_ptr<problem::LocalEvaluator> tanh = problem::LocalEvaluator::Create(comparison.problem, 1).value();
  EXPECT_EQ(RunMorlPg(settings, morl_pg, *tanh, 1).status().message(),
            "MORL-PG run: the evaluator's problem " + problem::ProblemSpecHash(comparison.problem) +
                " differs from the run's " + problem::ProblemSpecHash(settings.problem));
}

}  // namespace
}  // namespace neuroaction::coordinator
