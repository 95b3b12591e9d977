#include "common/problem/local/local_evaluator.h"

#include <cstdint>
#include <memory>
#include <vector>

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

}  // namespace
}  // namespace neuroaction::problem::testing
