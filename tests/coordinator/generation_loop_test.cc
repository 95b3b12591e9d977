#include "coordinator/generation_loop.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/policy/layout.h"
#include "common/problem/evaluator.h"
#include "common/problem/local/local_evaluator.h"
#include "common/problem/seed_derivation.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "coordinator/front.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

ExperimentSettings Settings(const std::string& json) {
  return ResolveExperimentConfig(ParseExperimentConfig(json, "test").value()).value();
}

TEST(GenerationLoopTest, StructuredPopulationsFollowPlatEmoAndKeepTheBudget) {
  struct Case {
    const char* algorithm;
    int population;
    int64_t generations;
  };
  // 50 requested: Das-Dennis H = 8 gives 45 vectors for 3 objectives, and
  // floor(1000 / 45) = 22 generations = 990 evaluations.
  for (const Case& c : {Case{"nsga2", 50, 20}, Case{"nsga3", 45, 22}, Case{"moead", 45, 22},
                        Case{"moeadd", 45, 22}, Case{"hype", 50, 20}}) {
    const ExperimentSettings settings = Settings(absl::StrCat(R"({"algorithm": ")", c.algorithm, R"("})"));
    std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 1).value();
    absl::StatusOr<std::unique_ptr<GenerationLoop>> loop = GenerationLoop::Create(settings, *evaluator);
    ASSERT_TRUE(loop.ok()) << c.algorithm << ": " << loop.status();
    EXPECT_EQ((*loop)->population(), c.population) << c.algorithm;
    EXPECT_EQ((*loop)->planned_generations(), c.generations) << c.algorithm;
    EXPECT_LE((*loop)->planned_generations() * (*loop)->population(), 1000);
    EXPECT_GT(((*loop)->planned_generations() + 1) * (*loop)->population(), 1000);
  }
}

TEST(GenerationLoopTest, GenerationsUseTheirCommonSeedsAndStopAtTheBudget) {
  const ExperimentSettings settings = Settings(R"({"population": 6, "evaluations": 20, "seed": 4})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, *evaluator).value();
  EXPECT_EQ(loop->planned_generations(), 3);
  while (!loop->done()) ASSERT_TRUE(loop->RunGeneration().ok());
  EXPECT_FALSE(loop->RunGeneration().ok());
  ASSERT_EQ(loop->history().size(), 3u);
  for (int64_t g = 1; g <= 3; ++g) {
    const GenerationRecord& record = loop->history()[static_cast<size_t>(g - 1)];
    EXPECT_EQ(record.generation, g);
    EXPECT_EQ(record.evaluations, 6 * g);
    EXPECT_EQ(record.episode_seeds, problem::TrainingSeeds(4, g, 2));
    EXPECT_GE(record.front_size, 1);
  }
}

TEST(GenerationLoopTest, InitialPopulationIsSb3Initialised) {
  // SB3's action_net gain is 0.01, so every initial action weight is tiny;
  // a uniform draw in [-1, 1] would put most of them far above 0.05.
  const ExperimentSettings settings = Settings(R"({"population": 4, "evaluations": 4})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 1).value();
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, *evaluator).value();
  ASSERT_TRUE(loop->RunGeneration().ok());
  const Eigen::MatrixXd& population = loop->algorithm().PopulationDecisions();
  ASSERT_EQ(population.rows(), 4);
  const policy::ParameterLayout layout = policy::ParameterLayout::ForArchitecture(settings.problem.architecture).value();
  const policy::TensorSlot* weight = layout.Find(policy::kActionWeightName);
  const policy::TensorSlot* bias = layout.Find(policy::HiddenBiasName(0));
  ASSERT_NE(weight, nullptr);
  ASSERT_NE(bias, nullptr);
  EXPECT_LT(population.middleCols(weight->start, weight->size()).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_GT(population.middleCols(weight->start, weight->size()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(population.middleCols(bias->start, bias->size()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(GenerationLoopTest, ShortRunImprovesOnTheInitialPopulation) {
  const ExperimentSettings settings = Settings(R"({"population": 20, "evaluations": 200, "seed": 1, "test_seeds": 10})");
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, *evaluator).value();
  ASSERT_TRUE(loop->RunGeneration().ok());
  const Eigen::MatrixXd initial = loop->algorithm().PopulationDecisions();
  while (!loop->done()) ASSERT_TRUE(loop->RunGeneration().ok());
  const Front front = loop->CurrentFront().value();

  // Training objectives, as the run reports them.
  EXPECT_GT(loop->history().back().hypervolume, loop->history().front().hypervolume);
  // The same comparison on seeds neither set was trained on.
  const std::vector<uint64_t> held_out = problem::TestSeeds(settings.seed, settings.test_seeds);
  const double hv_initial =
      FrontHypervolume(evaluator->Evaluate(initial, held_out, {})->objectives, settings.reference_point).value();
  const double hv_final =
      FrontHypervolume(evaluator->Evaluate(front.decisions, held_out, {})->objectives, settings.reference_point).value();
  EXPECT_GT(hv_final, hv_initial);
}

TEST(GenerationLoopTest, RunExperimentIsIndependentOfTheThreadCount) {
  const ExperimentSettings settings = Settings(R"({"population": 8, "evaluations": 24, "seed": 5, "test_seeds": 4})");
  std::unique_ptr<problem::LocalEvaluator> one = problem::LocalEvaluator::Create(settings.problem, 1).value();
  std::unique_ptr<problem::LocalEvaluator> three = problem::LocalEvaluator::Create(settings.problem, 3).value();
  const ExperimentResult a = RunExperiment(settings, *one).value();
  const ExperimentResult b = RunExperiment(settings, *three).value();
  ASSERT_EQ(a.front.size(), b.front.size());
  for (size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].decision, b.front[i].decision);
    EXPECT_EQ(a.front[i].train_objectives, b.front[i].train_objectives);
    EXPECT_EQ(a.front[i].test_objectives, b.front[i].test_objectives);
  }
  EXPECT_EQ(a.hv_train, b.hv_train);
  EXPECT_EQ(a.hv_test, b.hv_test);
  EXPECT_EQ(a.test_seeds, problem::TestSeeds(5, 4));
}

// Objectives that depend on the episode seeds as much as on the policy, as
// traffic does: a lucky seed gives a member better values. Counts the
// training evaluations it performed.
class SeedNoiseEvaluator : public problem::Evaluator {
 public:
  explicit SeedNoiseEvaluator(const problem::ProblemSpec& spec) : spec_(spec) {}
  const problem::ProblemSpec& spec() const override { return spec_; }

  static Eigen::RowVector3d Objectives(const Eigen::RowVectorXd& decision, std::span<const uint64_t> seeds) {
    const double luck = static_cast<double>(seeds[0] % 1000) / 1000.0;
    return Eigen::RowVector3d(-1.0 - decision.mean() - luck, -0.5 - 0.1 * decision[0] - 0.5 * luck, 1.0 - luck);
  }

  absl::StatusOr<problem::BatchEvaluation> Evaluate(const Eigen::MatrixXd& decisions, std::span<const uint64_t> seeds,
                                                    const problem::BatchOptions&) override {
    problem::BatchEvaluation result;
    result.objectives.resize(decisions.rows(), 3);
    for (Eigen::Index i = 0; i < decisions.rows(); ++i) result.objectives.row(i) = Objectives(decisions.row(i), seeds);
    if (!problem::IsTestSeed(seeds[0])) training_evaluations += decisions.rows();
    return result;
  }

  int64_t training_evaluations = 0;

 private:
  problem::ProblemSpec spec_;
};

// The remedies' settings: population 6, 42 evaluations = 6 + 3 x 12.
ExperimentSettings NoisySettings(const char* noise_handling) {
  return Settings(absl::StrCat(R"({"population": 6, "evaluations": 42, "seed": 3, "test_seeds": 4, "noise_handling": ")",
                               noise_handling, R"("})"));
}

TEST(NoiseHandlingTest, ReevaluationsCountTowardTheBudget) {
  for (const char* handling : {"reevaluate", "average"}) {
    const ExperimentSettings settings = NoisySettings(handling);
    SeedNoiseEvaluator evaluator(settings.problem);
    const ExperimentResult result = RunExperiment(settings, evaluator).value();
    EXPECT_EQ(result.generations, 4) << handling;
    EXPECT_EQ(result.evaluations, 42) << handling;
    EXPECT_EQ(evaluator.training_evaluations, 42) << handling;
    EXPECT_EQ(result.training_episodes, 84) << handling;
    std::vector<int64_t> evaluations;
    for (const GenerationRecord& record : result.history) evaluations.push_back(record.evaluations);
    EXPECT_EQ(evaluations, (std::vector<int64_t>{6, 18, 30, 42})) << handling;
  }
  // 1000 evaluations of 50: the initial population and 9 generations of 100.
  const ExperimentSettings paper = Settings(R"({"noise_handling": "average"})");
  SeedNoiseEvaluator evaluator(paper.problem);
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(paper, evaluator).value();
  EXPECT_EQ(loop->planned_generations(), 10);
  EXPECT_EQ(loop->planned_evaluations(), 950);
}

TEST(NoiseHandlingTest, ReevaluateGivesSurvivorsTheValuesOfEachGenerationsSeeds) {
  for (const char* handling : {"none", "reevaluate"}) {
    const ExperimentSettings settings = NoisySettings(handling);
    SeedNoiseEvaluator evaluator(settings.problem);
    std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, evaluator).value();
    int stale = 0;
    while (!loop->done()) {
      const GenerationRecord record = loop->RunGeneration().value();
      const Eigen::MatrixXd& x = loop->algorithm().PopulationDecisions();
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        const Eigen::RowVector3d now = SeedNoiseEvaluator::Objectives(x.row(i), record.episode_seeds);
        if (std::string(handling) == "reevaluate") {
          EXPECT_EQ(loop->algorithm().PopulationObjectives().row(i), now) << "generation " << record.generation;
        }
        stale += loop->algorithm().PopulationObjectives().row(i) == now ? 0 : 1;
      }
    }
    // Without re-evaluation survivors keep the values of their first seeds.
    if (std::string(handling) == "none") {
      EXPECT_GT(stale, 0);
    }
  }
}

TEST(NoiseHandlingTest, AverageGivesSurvivorsTheMeanOfAllTheirEvaluations) {
  const ExperimentSettings settings = NoisySettings("average");
  SeedNoiseEvaluator evaluator(settings.problem);
  std::unique_ptr<GenerationLoop> loop = GenerationLoop::Create(settings, evaluator).value();
  int survivors = 0;
  while (!loop->done()) {
    const int64_t g = loop->RunGeneration().value().generation;
    const Eigen::MatrixXd& x = loop->algorithm().PopulationDecisions();
    const std::vector<int>& counts = loop->algorithm().MeasurementCounts();
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      // Evaluated in each of the last n generations, summed in that order.
      const int n = counts[static_cast<size_t>(i)];
      ASSERT_LE(n, g);
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      for (int64_t h = g - n + 1; h <= g; ++h) {
        const Eigen::RowVector3d values =
            SeedNoiseEvaluator::Objectives(x.row(i), problem::TrainingSeeds(settings.seed, h, 2));
        sum = h == g - n + 1 ? values : Eigen::RowVector3d(sum + values);
      }
      EXPECT_EQ(loop->algorithm().PopulationObjectives().row(i), sum / n)
          << "generation " << g << ", member " << i << ", " << n << " evaluations";
      survivors += n > 1 ? 1 : 0;
    }
  }
  EXPECT_GT(survivors, 0);
}

TEST(FrontTest, KeepsDistinctNonDominatedPoliciesInObjectiveOrder) {
  Eigen::MatrixXd decisions(5, 2);
  decisions << 1, 1,  //
      2, 2,           //
      1, 1,           // a copy of row 0
      3, 3,           //
      4, 4;
  Eigen::MatrixXd objectives(5, 3);
  objectives << -5, -1, 0,  //
      -9, 0, 1,             //
      -5, -1, 0,            //
      -4, -1, 0,            // dominated by row 0
      -1, -8, 0.5;
  const Front front = ExtractFront(decisions, objectives).value();
  EXPECT_EQ(front.rows, (std::vector<int>{1, 0, 4}));
  EXPECT_EQ(front.objectives.row(0), objectives.row(1));
  EXPECT_EQ(front.decisions.row(2), decisions.row(4));
}

TEST(FrontTest, HypervolumeCountsOnlyPointsInsideTheReferenceBox) {
  const Eigen::Vector3d reference(0, 0, 1);
  Eigen::MatrixXd outside(2, 3);
  outside << -10, -10, 1,  // crashes every episode: on the boundary
      0, -3, 0;            // never fast: on the boundary
  EXPECT_EQ(FrontHypervolume(outside, reference).value(), 0.0);
  Eigen::MatrixXd mixed(3, 3);
  mixed << -10, -10, 1,  //
      -2, -3, 0.5,       //
      0, -3, 0;
  EXPECT_DOUBLE_EQ(FrontHypervolume(mixed, reference).value(), 2.0 * 3.0 * 0.5);
}

}  // namespace
}  // namespace neuroaction::coordinator
