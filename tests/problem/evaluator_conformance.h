// The contract every problem::Evaluator implementation keeps (evaluator.h),
// as a typed GoogleTest suite. An implementation instantiates it with a
// factory type:
//
//   struct MyFactory {
//     // The evaluator under test for `spec` (it may start processes).
//     static absl::StatusOr<std::unique_ptr<problem::Evaluator>> Make(const problem::ProblemSpec& spec);
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, EvaluatorConformanceTest, ::testing::Types<MyFactory>);
//
// The reference is EvaluatePolicy: every row of every batch must equal it
// bit for bit, whatever the evaluator's threads, processes or batching.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/problem/evaluator.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/problem_spec.h"
#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::problem::testing {

template <typename Factory>
class EvaluatorConformanceTest : public ::testing::Test {
 protected:
  std::unique_ptr<Evaluator> MakeEvaluator(const ProblemSpec& spec = DefaultSpec()) {
    absl::StatusOr<std::unique_ptr<Evaluator>> evaluator = Factory::Make(spec);
    EXPECT_TRUE(evaluator.ok()) << evaluator.status();
    return evaluator.ok() ? *std::move(evaluator) : nullptr;
  }

  static PolicyEvaluation Reference(const Eigen::MatrixXd& batch, int row, std::span<const uint64_t> seeds) {
    const Eigen::VectorXd vector = batch.row(row).transpose();
    return EvaluatePolicy(DefaultSpec(), std::span<const double>(vector.data(), static_cast<size_t>(vector.size())),
                          seeds)
        .value();
  }
};

TYPED_TEST_SUITE_P(EvaluatorConformanceTest);

TYPED_TEST_P(EvaluatorConformanceTest, EveryRowEqualsEvaluatePolicyBitForBitInInputOrder) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  const Eigen::MatrixXd batch = UniformDecisions(7, 2053, 99);
  const std::vector<uint64_t> seeds = {5, 6};
  // Twice: whatever the evaluator keeps between batches must not leak into results.
  for (int repeat = 0; repeat < 2; ++repeat) {
    absl::StatusOr<BatchEvaluation> result = evaluator->Evaluate(batch, seeds, {});
    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_EQ(result->objectives.rows(), 7);
    ASSERT_EQ(result->objectives.cols(), 3);
    EXPECT_TRUE(result->episodes.empty()) << "episodes are returned only when asked for";
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(Eigen::Vector3d(result->objectives.row(i).transpose()), this->Reference(batch, i, seeds).objectives)
          << "row " << i << ", repeat " << repeat;
    }
  }
}

TYPED_TEST_P(EvaluatorConformanceTest, EpisodesWhenAskedEqualEvaluatePolicysInSeedOrder) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  const Eigen::MatrixXd batch = UniformDecisions(3, 2053, 7);
  const std::vector<uint64_t> seeds = {11, 3, 42};
  BatchOptions options;
  options.include_episodes = true;
  absl::StatusOr<BatchEvaluation> result = evaluator->Evaluate(batch, seeds, options);
  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_EQ(result->episodes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const PolicyEvaluation expected = this->Reference(batch, i, seeds);
    EXPECT_EQ(result->episodes[static_cast<size_t>(i)], expected.episodes) << "row " << i;
  }
}

// A front member's test re-evaluation: many seeds per row (an evaluator may
// cut them into chunks, as the remote one does above 10); objectives and
// episodes are still EvaluatePolicy's on the whole seed list, bit for bit.
TYPED_TEST_P(EvaluatorConformanceTest, ManySeedsPerRowGiveEvaluatePolicysValues) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  const Eigen::MatrixXd batch = UniformDecisions(3, 2053, 23);
  std::vector<uint64_t> seeds;
  for (uint64_t seed = 100; seed < 123; ++seed) seeds.push_back(seed * 7919 % 1000);
  for (const bool include_episodes : {false, true}) {
    BatchOptions options;
    options.include_episodes = include_episodes;
    absl::StatusOr<BatchEvaluation> result = evaluator->Evaluate(batch, seeds, options);
    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_EQ(result->episodes.size(), include_episodes ? 3u : 0u);
    for (int i = 0; i < 3; ++i) {
      const PolicyEvaluation expected = this->Reference(batch, i, seeds);
      EXPECT_EQ(Eigen::Vector3d(result->objectives.row(i).transpose()), expected.objectives) << "row " << i;
      if (include_episodes) {
        EXPECT_EQ(result->episodes[static_cast<size_t>(i)], expected.episodes) << "row " << i;
      }
    }
  }
}

TYPED_TEST_P(EvaluatorConformanceTest, RowsAreNotMixedUp) {
  // Different policies on the same seeds almost never tie in all three
  // objectives, so reversing the batch must reverse the results exactly.
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  const Eigen::MatrixXd batch = UniformDecisions(8, 2053, 5);
  const std::vector<uint64_t> seeds = {1, 2};
  const BatchEvaluation forward = evaluator->Evaluate(batch, seeds, {}).value();
  const Eigen::MatrixXd reversed = batch.colwise().reverse();
  const BatchEvaluation backward = evaluator->Evaluate(reversed, seeds, {}).value();
  int distinct = 0;
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(forward.objectives.row(i), backward.objectives.row(7 - i)) << "row " << i;
    if (i > 0 && forward.objectives.row(i) != forward.objectives.row(i - 1)) ++distinct;
  }
  EXPECT_GT(distinct, 3) << "the rows should be told apart by their objectives";
}

TYPED_TEST_P(EvaluatorConformanceTest, EmptyBatchGivesAnEmptyResult) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  absl::StatusOr<BatchEvaluation> empty = evaluator->Evaluate(Eigen::MatrixXd(0, 2053), std::vector<uint64_t>{1}, {});
  ASSERT_TRUE(empty.ok()) << empty.status();
  EXPECT_EQ(empty->objectives.rows(), 0);
}

TYPED_TEST_P(EvaluatorConformanceTest, ErrorsAreInvalidArgumentAndNameTheFirstBadRow) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  Eigen::MatrixXd batch = UniformDecisions(6, 2053, 1);
  batch(3, 100) = std::nan("");
  batch(5, 0) = INFINITY;
  absl::StatusOr<BatchEvaluation> result = evaluator->Evaluate(batch, std::vector<uint64_t>{1}, {});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument) << result.status();
  EXPECT_NE(result.status().message().find("decision row 3"), std::string::npos) << result.status();

  absl::StatusOr<BatchEvaluation> narrow =
      evaluator->Evaluate(UniformDecisions(2, 2053, 1).leftCols(100), std::vector<uint64_t>{1}, {});
  ASSERT_FALSE(narrow.ok());
  EXPECT_EQ(narrow.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(narrow.status().message().find("100 columns, expected 2053"), std::string::npos) << narrow.status();

  absl::StatusOr<BatchEvaluation> no_seeds = evaluator->Evaluate(UniformDecisions(2, 2053, 1), {}, {});
  ASSERT_FALSE(no_seeds.ok());
  EXPECT_EQ(no_seeds.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(no_seeds.status().message().find("no episode seeds"), std::string::npos) << no_seeds.status();

  // A failed batch leaves the evaluator usable.
  EXPECT_TRUE(evaluator->Evaluate(UniformDecisions(2, 2053, 1), std::vector<uint64_t>{1}, {}).ok());
}

TYPED_TEST_P(EvaluatorConformanceTest, ReportsTheProblemItEvaluates) {
  std::unique_ptr<Evaluator> evaluator = this->MakeEvaluator();
  ASSERT_NE(evaluator, nullptr);
  EXPECT_EQ(ProblemSpecToJson(evaluator->spec()), ProblemSpecToJson(DefaultSpec()));
}

REGISTER_TYPED_TEST_SUITE_P(EvaluatorConformanceTest, EveryRowEqualsEvaluatePolicyBitForBitInInputOrder,
                            EpisodesWhenAskedEqualEvaluatePolicysInSeedOrder, ManySeedsPerRowGiveEvaluatePolicysValues,
                            RowsAreNotMixedUp,
                            EmptyBatchGivesAnEmptyResult, ErrorsAreInvalidArgumentAndNameTheFirstBadRow,
                            ReportsTheProblemItEvaluates);

}  // namespace neuroaction::problem::testing
