// Remeasure for noisy objectives, for every algorithm the registry builds:
// kReplace makes a member's values its newest measurement, kAverage the mean
// of all its measurements; survivors carry their counts and sums through
// environmental selection and through save / restore.
#include <limits>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/moea/algorithm_registry.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "gtest/gtest.h"

namespace neuroaction::moea {
namespace {

class Remeasure : public ::testing::TestWithParam<std::string> {};

std::unique_ptr<Algorithm> Make(const std::string& name, const TestProblem& problem, uint64_t seed) {
  absl::StatusOr<std::unique_ptr<Algorithm>> algorithm = MakeAlgorithm(name, SetupFor(problem, 24, seed));
  EXPECT_TRUE(algorithm.ok()) << algorithm.status();
  return algorithm.ok() ? *std::move(algorithm) : nullptr;
}

// A second measurement of a noisy problem: the true values plus a shift.
ObjectiveMatrix Shifted(const TestProblem& problem, const DecisionMatrix& decisions, double shift) {
  return (problem.Evaluate(decisions)->array() + shift).matrix();
}

// One generation with the population remeasured (shifted by `shift`) before
// the offspring are told.
void RemeasuredGeneration(Algorithm& algorithm, const TestProblem& problem, double shift, Remeasurement rule) {
  const DecisionMatrix offspring = *algorithm.Ask();
  ASSERT_TRUE(algorithm.Remeasure(Evaluations{Shifted(problem, algorithm.PopulationDecisions(), shift), {}}, rule).ok());
  ASSERT_TRUE(algorithm.Tell(offspring, Evaluations{*problem.Evaluate(offspring), {}}).ok());
}

TEST_P(Remeasure, ReplaceTakesTheNewValuesBeforeSelection) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  std::unique_ptr<Algorithm> algorithm = Make(GetParam(), *dtlz2, 5);
  ASSERT_TRUE(RunGenerations(*algorithm, *dtlz2, 3).ok());
  EXPECT_EQ(algorithm->MeasurementCounts(), std::vector<int>(algorithm->PopulationDecisions().rows(), 1));
  ASSERT_TRUE(algorithm->Ask().ok());
  const ObjectiveMatrix measured = Shifted(*dtlz2, algorithm->PopulationDecisions(), 0.5);
  ASSERT_TRUE(algorithm->Remeasure(Evaluations{measured, {}}, Remeasurement::kReplace).ok());
  EXPECT_EQ(algorithm->PopulationObjectives(), measured);
  EXPECT_EQ(algorithm->MeasurementCounts(), std::vector<int>(algorithm->PopulationDecisions().rows(), 2));
}

TEST_P(Remeasure, AverageKeepsEachSurvivorsMeanThroughSelection) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  std::unique_ptr<Algorithm> algorithm = Make(GetParam(), *dtlz2, 9);
  ASSERT_TRUE(RunGenerations(*algorithm, *dtlz2, 2).ok());
  // Measurements 2 and 3 are shifted by 0.25 and 0.5; the mean of n
  // measurements of x is (f(x) + (f(x) + 0.25) + (f(x) + 0.5)) / n, summed in
  // that order.
  const double shifts[] = {0.25, 0.5};
  for (double shift : shifts) RemeasuredGeneration(*algorithm, *dtlz2, shift, Remeasurement::kAverage);
  const DecisionMatrix& x = algorithm->PopulationDecisions();
  const ObjectiveMatrix f = *dtlz2->Evaluate(x);
  const std::vector<int>& counts = algorithm->MeasurementCounts();
  ASSERT_EQ(static_cast<Eigen::Index>(counts.size()), x.rows());
  int survivors = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const int n = counts[static_cast<size_t>(i)];
    ASSERT_TRUE(n >= 1 && n <= 3) << "member " << i << " has " << n << " measurements";
    Eigen::RowVectorXd sum = f.row(i);
    for (int m = 3 - n + 1; m < 3; ++m) {
      // A member measured n times entered n generations ago: its later
      // measurements are the last n - 1 shifts.
      sum = sum + (f.row(i).array() + shifts[m - 1]).matrix();
    }
    EXPECT_EQ(algorithm->PopulationObjectives().row(i), sum / n) << "member " << i << ", " << n << " measurements";
    survivors += n > 1 ? 1 : 0;
  }
  EXPECT_GT(survivors, 0);  // else the test would check only newcomers
}

TEST_P(Remeasure, SaveRestoreCarriesTheMeasurements) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  std::unique_ptr<Algorithm> original = Make(GetParam(), *zdt1, 3);
  ASSERT_TRUE(RunGenerations(*original, *zdt1, 2).ok());
  neuroaction::proto::AlgorithmState plain;
  ASSERT_TRUE(original->SaveState(&plain).ok());
  EXPECT_FALSE(plain.integer_vectors().contains("measurement_counts"));  // as before Remeasure existed
  for (double shift : {0.1, 0.2}) RemeasuredGeneration(*original, *zdt1, shift, Remeasurement::kAverage);
  neuroaction::proto::AlgorithmState state;
  ASSERT_TRUE(original->SaveState(&state).ok());
  std::string bytes;
  ASSERT_TRUE(state.SerializeToString(&bytes));
  ASSERT_TRUE(state.ParseFromString(bytes));

  std::unique_ptr<Algorithm> restored = Make(GetParam(), *zdt1, 77);
  ASSERT_TRUE(restored->RestoreState(state).ok());
  EXPECT_EQ(restored->MeasurementCounts(), original->MeasurementCounts());
  for (double shift : {0.3, 0.4, 0.5}) {
    RemeasuredGeneration(*original, *zdt1, shift, Remeasurement::kAverage);
    RemeasuredGeneration(*restored, *zdt1, shift, Remeasurement::kAverage);
  }
  EXPECT_EQ(restored->PopulationDecisions(), original->PopulationDecisions());
  EXPECT_EQ(restored->PopulationObjectives(), original->PopulationObjectives());
  EXPECT_EQ(restored->MeasurementCounts(), original->MeasurementCounts());

  neuroaction::proto::AlgorithmState short_counts = state;
  (*short_counts.mutable_integer_vectors())["measurement_counts"].mutable_data()->RemoveLast();
  EXPECT_EQ(restored->RestoreState(short_counts).code(), absl::StatusCode::kInvalidArgument);
}

TEST_P(Remeasure, RefusesMeasurementsOutsideAPendingGenerationOrOfTheWrongShape) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  std::unique_ptr<Algorithm> algorithm = Make(GetParam(), *zdt1, 1);
  ASSERT_TRUE(RunGenerations(*algorithm, *zdt1, 1).ok());
  const ObjectiveMatrix f = *zdt1->Evaluate(algorithm->PopulationDecisions());
  const absl::Status idle = algorithm->Remeasure(Evaluations{f, {}}, Remeasurement::kAverage);
  EXPECT_EQ(idle.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(idle.message(), GetParam() + ": Remeasure without a pending Ask");
  ASSERT_TRUE(algorithm->Ask().ok());
  const absl::Status short_batch =
      algorithm->Remeasure(Evaluations{f.topRows(f.rows() - 1), {}}, Remeasurement::kAverage);
  EXPECT_EQ(short_batch.message(), absl::StrCat(GetParam(), ": got ", f.rows() - 1,
                                                " objective rows for a population of ", f.rows(), " members"));
  ObjectiveMatrix infinite = f;
  infinite(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(algorithm->Remeasure(Evaluations{infinite, {}}, Remeasurement::kReplace).message(),
            GetParam() + ": objective 0 of member 1 is inf, expected a finite value");
  EXPECT_EQ(algorithm->MeasurementCounts(), std::vector<int>(f.rows(), 1));  // refusals changed nothing
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Remeasure, ::testing::Values("nsga2", "nsga3", "moead", "moeadd", "hype"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace neuroaction::moea
