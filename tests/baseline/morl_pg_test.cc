#include "common/baseline/morl_pg.h"

#include <cstdint>
#include <memory>

#include "common/problem/problem_spec.h"
#include "common/problem/seed_derivation.h"
#include "gtest/gtest.h"
#include "tests/baseline/relu_spec.h"

namespace neuroaction::baseline {
namespace {

using testing::ReluSpec;

// The paper's protocol: 1000 evaluations x 2 episodes = 2000 episodes, 10
// weight vectors; 20 go to scoring, 198 to each learner (19 batches of 10
// and one of 8), 2000 in all.
TEST(MorlPgBudget, PaperSettingsCostExactlyOneEvolutionaryRun) {
  const MorlPgSettings settings;
  const MorlPgBudget budget = PlanMorlPgBudget(settings, 10).value();
  EXPECT_EQ(budget.policies, 10);
  EXPECT_EQ(budget.scoring_episodes, 20);
  EXPECT_EQ(budget.episodes_per_policy, 198);
  EXPECT_EQ(budget.updates, 20);
  EXPECT_EQ(budget.training_episodes, 1980);
  EXPECT_EQ(budget.total_episodes, 2000);
}

TEST(MorlPgBudget, NamesABudgetTooSmallForTheLearners) {
  MorlPgSettings settings;
  settings.episode_budget = 25;
  EXPECT_EQ(PlanMorlPgBudget(settings, 10).status().message(),
            "MORL-PG episode_budget = 25 leaves no training episode for 10 policies after 20 scoring episodes; "
            "expected at least 30");
}

TEST(MorlPgWeights, TenDasDennisVectorsOnTheSimplex) {
  const Eigen::MatrixXd weights = MorlPgWeights(10).value();
  ASSERT_EQ(weights.rows(), 10);
  ASSERT_EQ(weights.cols(), 3);
  for (Eigen::Index i = 0; i < weights.rows(); ++i) {
    EXPECT_NEAR(weights.row(i).sum(), 1.0, 1e-15);
    EXPECT_GE(weights.row(i).minCoeff(), 0.0);
    for (Eigen::Index j = 0; j < i; ++j) EXPECT_NE(weights.row(i), weights.row(j));
  }
  // Each objective alone is one of them (H = 3: components in thirds).
  EXPECT_EQ(weights.row(0), Eigen::RowVector3d(1, 0, 0));
}

TEST(MorlPgSettings, RejectsBadValues) {
  MorlPgSettings settings;
  settings.batch_episodes = 0;
  EXPECT_EQ(ValidateMorlPgSettings(settings).message(), "MORL-PG batch_episodes = 0: expected an integer >= 1");
  settings = MorlPgSettings{};
  settings.reinforce.adam.learning_rate = -1;
  EXPECT_EQ(ValidateMorlPgSettings(settings).message(), "Adam learning_rate = -1: expected a finite number > 0");
}

struct Trained {
  Eigen::MatrixXd parameters;
  int64_t training_episodes = 0;
  int updates = 0;
};

Trained Train(uint64_t run_seed, int threads) {
  MorlPgSettings settings;
  settings.weight_vectors = 3;  // the three corners
  settings.episode_budget = 3 * 2 + 3 * 6;
  settings.batch_episodes = 4;
  std::unique_ptr<MorlPgTrainer> trainer = MorlPgTrainer::Create(ReluSpec(), settings, run_seed, threads).value();
  Trained trained;
  while (!trainer->done()) {
    const MorlPgUpdate update = trainer->RunUpdate().value();
    trained.training_episodes = update.training_episodes;
    EXPECT_EQ(update.seeds, problem::TrainingSeeds(run_seed, update.update, update.update == 1 ? 4 : 2));
    EXPECT_EQ(update.batch_objectives.rows(), 3);
    ++trained.updates;
  }
  EXPECT_EQ(trainer->RunUpdate().status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(trainer->budget().total_episodes, 24);
  trained.parameters = trainer->Parameters();
  return trained;
}

// A pure function of the run seed: the same seed gives the same weights bit
// for bit on one thread or two; another seed gives others. The episodes used
// are the planned ones.
TEST(MorlPgTrainer, IsAPureFunctionOfTheRunSeedAndUsesItsBudget) {
  const Trained one_thread = Train(5, 1);
  const Trained two_threads = Train(5, 2);
  EXPECT_EQ(one_thread.updates, 2);
  EXPECT_EQ(one_thread.training_episodes, 18);
  ASSERT_EQ(one_thread.parameters.rows(), 3);
  ASSERT_EQ(one_thread.parameters.cols(), 2053);
  EXPECT_TRUE((one_thread.parameters.array() == two_threads.parameters.array()).all());
  const Trained other_seed = Train(6, 2);
  EXPECT_FALSE((one_thread.parameters.array() == other_seed.parameters.array()).all());
}

}  // namespace
}  // namespace neuroaction::baseline
