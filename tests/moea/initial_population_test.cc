// AlgorithmSetup::initial_population, for every algorithm the registry
// builds: the given population is the first batch, the run after it is the
// run the algorithm would have made from that batch had it drawn it itself,
// and a population that does not fit is refused with a message naming why.
#include <memory>
#include <string>

#include "common/moea/algorithm_registry.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "gtest/gtest.h"
#include "tests/moea/continuation.h"

namespace neuroaction::moea {
namespace {

class InitialPopulation : public ::testing::TestWithParam<std::string> {};

std::unique_ptr<Algorithm> Make(const std::string& name, const AlgorithmSetup& setup) {
  absl::StatusOr<std::unique_ptr<Algorithm>> algorithm = MakeAlgorithm(name, setup);
  EXPECT_TRUE(algorithm.ok()) << algorithm.status();
  return algorithm.ok() ? *std::move(algorithm) : nullptr;
}

TEST_P(InitialPopulation, GivenDrawContinuesAsTheAlgorithmsOwn) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  const AlgorithmSetup drawing = SetupFor(*dtlz2, 24, 17);
  std::unique_ptr<Algorithm> original = Make(GetParam(), drawing);
  ASSERT_NE(original, nullptr);
  const DecisionMatrix drawn = *original->Ask();

  AlgorithmSetup given = drawing;
  given.initial_population = drawn;
  std::unique_ptr<Algorithm> supplied = Make(GetParam(), given);
  ASSERT_NE(supplied, nullptr);
  testing::ExpectIdenticalContinuation(*original, *supplied, *dtlz2, 6);
  EXPECT_EQ(supplied->Generation(), 6);
  EXPECT_EQ(supplied->EvaluationCount(), 6 * supplied->PopulationSize());
}

TEST_P(InitialPopulation, AnyPopulationInsideTheBoundsIsTheFirstBatch) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  AlgorithmSetup setup = SetupFor(*zdt1, 24, 3);
  const int size = Make(GetParam(), setup)->PopulationSize();
  DecisionMatrix corners(size, setup.bounds.lower.size());
  for (int i = 0; i < size; ++i) {
    corners.row(i) = (i % 2 == 0 ? setup.bounds.lower : setup.bounds.upper).transpose();
  }
  setup.initial_population = corners;
  std::unique_ptr<Algorithm> algorithm = Make(GetParam(), setup);
  ASSERT_NE(algorithm, nullptr);
  EXPECT_EQ(*algorithm->Ask(), corners);
  EXPECT_EQ(algorithm->Generation(), 0);
  ASSERT_TRUE(algorithm->Tell(corners, Evaluations{*zdt1->Evaluate(corners), {}}).ok());
  EXPECT_EQ(algorithm->Generation(), 1);
  EXPECT_EQ(algorithm->EvaluationCount(), size);
}

TEST_P(InitialPopulation, RefusesAPopulationThatDoesNotFit) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  AlgorithmSetup setup = SetupFor(*zdt1, 24, 3);
  const Eigen::Index variables = setup.bounds.lower.size();

  setup.initial_population = DecisionMatrix::Constant(5, variables, 0.5);
  std::unique_ptr<Algorithm> too_few = Make(GetParam(), setup);
  ASSERT_NE(too_few, nullptr);
  const absl::Status rows = too_few->Ask().status();
  EXPECT_EQ(rows.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(rows.message().find("initial population has 5 candidates, expected the population size"),
            absl::string_view::npos)
      << rows;

  setup.initial_population = DecisionMatrix::Constant(24, variables + 1, 0.5);
  const absl::Status columns = MakeAlgorithm(GetParam(), setup).status();
  EXPECT_EQ(columns.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(columns.message().find("initial population has 31 variables per candidate, expected 30"),
            absl::string_view::npos)
      << columns;

  setup.initial_population = DecisionMatrix::Constant(24, variables, 0.5);
  setup.initial_population(3, 7) = 1.5;
  const absl::Status outside = MakeAlgorithm(GetParam(), setup).status();
  EXPECT_EQ(outside.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(outside.message().find("variable 7 of candidate 3 is 1.5, expected a value in [0, 1]"),
            absl::string_view::npos)
      << outside;
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, InitialPopulation,
                         ::testing::Values("nsga2", "nsga3", "moead", "moeadd", "hype"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace neuroaction::moea
