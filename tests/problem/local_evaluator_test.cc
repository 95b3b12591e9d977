#include "common/problem/local/local_evaluator.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/policy/architecture.h"
#include "common/problem/problem_spec.h"
#include "gtest/gtest.h"
#include "tests/problem/evaluator_conformance.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::problem::testing {
namespace {

template <int kThreads>
struct LocalEvaluatorOn {
  static absl::StatusOr<std::unique_ptr<Evaluator>> Make(const ProblemSpec& spec) {
    absl::StatusOr<std::unique_ptr<LocalEvaluator>> evaluator = LocalEvaluator::Create(spec, kThreads);
    if (!evaluator.ok()) return evaluator.status();
    return std::unique_ptr<Evaluator>(*std::move(evaluator));
  }
};

using LocalEvaluators = ::testing::Types<LocalEvaluatorOn<1>, LocalEvaluatorOn<2>, LocalEvaluatorOn<3>>;
INSTANTIATE_TYPED_TEST_SUITE_P(Local, EvaluatorConformanceTest, LocalEvaluators);

TEST(LocalEvaluatorTest, ReportsItsThreads) {
  for (int threads : {1, 2, 3}) {
    EXPECT_EQ(LocalEvaluator::Create(DefaultSpec(), threads).value()->threads(), threads);
  }
}

TEST(LocalEvaluatorTest, RefusesBadThreadCountsAndProblems) {
  const ProblemSpec spec = DefaultSpec();
  absl::StatusOr<std::unique_ptr<LocalEvaluator>> none = LocalEvaluator::Create(spec, 0);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().message(), "local evaluator threads = 0, expected 1..1024");
  ProblemSpec mismatched = spec;
  mismatched.architecture.observation_size = 24;
  EXPECT_EQ(LocalEvaluator::Create(mismatched, 1).status().code(), absl::StatusCode::kInvalidArgument);
}

// A worker's batch of candidates on different seed lists (one candidate's
// seeds cut into chunks among them): each row's objectives and episodes are
// those of Evaluate on that row alone, bit for bit.
TEST(LocalEvaluatorTest, EachRowOnItsOwnSeedsEqualsEvaluatingItAlone) {
  const ProblemSpec spec = DefaultSpec();
  const Eigen::MatrixXd decisions = UniformDecisions(4, policy::ParameterCount(spec.architecture), 11);
  const std::vector<std::vector<uint64_t>> seeds = {{1, 2, 3}, {4}, {1, 2, 3}, {9, 8}};
  const std::vector<std::span<const uint64_t>> views(seeds.begin(), seeds.end());
  std::unique_ptr<LocalEvaluator> evaluator = LocalEvaluator::Create(spec, 2).value();
  const absl::StatusOr<BatchEvaluation> each = evaluator->EvaluateEach(decisions, views, {.include_episodes = true});
  ASSERT_TRUE(each.ok()) << each.status();
  for (Eigen::Index i = 0; i < decisions.rows(); ++i) {
    const absl::StatusOr<BatchEvaluation> alone =
        evaluator->Evaluate(decisions.row(i), seeds[static_cast<size_t>(i)], {.include_episodes = true});
    ASSERT_TRUE(alone.ok()) << alone.status();
    for (int m = 0; m < 3; ++m) EXPECT_EQ(each->objectives(i, m), alone->objectives(0, m)) << "row " << i;
    ASSERT_EQ(each->episodes[static_cast<size_t>(i)].size(), seeds[static_cast<size_t>(i)].size());
    for (size_t j = 0; j < seeds[static_cast<size_t>(i)].size(); ++j) {
      const EpisodeOutcome& a = each->episodes[static_cast<size_t>(i)][j];
      const EpisodeOutcome& b = alone->episodes[0][j];
      EXPECT_EQ(a.seed, seeds[static_cast<size_t>(i)][j]);
      EXPECT_EQ(a.seed, b.seed);
      EXPECT_EQ(a.steps, b.steps);
      EXPECT_EQ(a.high_speed, b.high_speed);
      EXPECT_EQ(a.right_lane, b.right_lane);
      EXPECT_EQ(a.collision, b.collision);
      EXPECT_EQ(a.reward, b.reward);
    }
  }
}

// A batch its caller gives up on ends CANCELLED, naming how far it got, and
// the evaluator's next batch gives the same values as ever.
TEST(LocalEvaluatorTest, AnAbandonedBatchIsCancelledAndTheNextOneIsUnaffected) {
  const ProblemSpec spec = DefaultSpec();
  const Eigen::MatrixXd decisions = UniformDecisions(40, policy::ParameterCount(spec.architecture), 5);
  const std::vector<uint64_t> seeds = {1, 2, 3};
  const std::vector<std::span<const uint64_t>> views(40, seeds);
  std::unique_ptr<LocalEvaluator> evaluator = LocalEvaluator::Create(spec, 2).value();
  const absl::StatusOr<BatchEvaluation> reference = evaluator->EvaluateEach(decisions, views, {});
  ASSERT_TRUE(reference.ok()) << reference.status();

  const absl::StatusOr<BatchEvaluation> abandoned = evaluator->EvaluateEach(decisions, views, {}, [] { return true; });
  ASSERT_EQ(abandoned.status().code(), absl::StatusCode::kCancelled);
  EXPECT_NE(abandoned.status().message().find("abandoned by its caller after "), std::string::npos)
      << abandoned.status();
  EXPECT_NE(abandoned.status().message().find(" of 120 episodes"), std::string::npos) << abandoned.status();

  const absl::StatusOr<BatchEvaluation> again = evaluator->EvaluateEach(decisions, views, {}, [] { return false; });
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->objectives, reference->objectives);
}

TEST(LocalEvaluatorTest, EachRowNeedsOneNonEmptySeedList) {
  const ProblemSpec spec = DefaultSpec();
  const Eigen::MatrixXd decisions = UniformDecisions(2, policy::ParameterCount(spec.architecture), 11);
  std::unique_ptr<LocalEvaluator> evaluator = LocalEvaluator::Create(spec, 1).value();
  const std::vector<uint64_t> seeds = {1, 2};
  const std::vector<std::span<const uint64_t>> one = {seeds};
  EXPECT_EQ(evaluator->EvaluateEach(decisions, one, {}).status().message(),
            "Evaluate: 1 seed lists for 2 decision rows, expected one per row");
  const std::vector<std::span<const uint64_t>> second_empty = {seeds, {}};
  EXPECT_EQ(evaluator->EvaluateEach(decisions, second_empty, {}).status().message(),
            "Evaluate: decision row 1 has no episode seeds, expected at least one");
}

}  // namespace
}  // namespace neuroaction::problem::testing
