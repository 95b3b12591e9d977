// Saving mid-run and restoring into a fresh object continues the run bit for
// bit, for every algorithm the registry builds.
#include <string>

#include "common/moea/algorithm_registry.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "gtest/gtest.h"

namespace neuroaction::moea {
namespace {

class SaveRestore : public ::testing::TestWithParam<std::string> {};

std::unique_ptr<Algorithm> Make(const std::string& name, const TestProblem& problem, uint64_t seed) {
  absl::StatusOr<std::unique_ptr<Algorithm>> algorithm = MakeAlgorithm(name, SetupFor(problem, 24, seed));
  EXPECT_TRUE(algorithm.ok()) << algorithm.status();
  return algorithm.ok() ? *std::move(algorithm) : nullptr;
}

// Serialises through bytes, as a checkpoint file would.
neuroaction::proto::AlgorithmState RoundTrip(const Algorithm& algorithm) {
  neuroaction::proto::AlgorithmState state;
  EXPECT_TRUE(algorithm.SaveState(&state).ok());
  std::string bytes;
  EXPECT_TRUE(state.SerializeToString(&bytes));
  neuroaction::proto::AlgorithmState parsed;
  EXPECT_TRUE(parsed.ParseFromString(bytes));
  return parsed;
}

TEST_P(SaveRestore, ContinuesBitIdentically) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  std::unique_ptr<Algorithm> original = Make(GetParam(), *dtlz2, 17);
  ASSERT_NE(original, nullptr);
  ASSERT_TRUE(RunGenerations(*original, *dtlz2, 6).ok());
  const neuroaction::proto::AlgorithmState state = RoundTrip(*original);
  EXPECT_EQ(state.algorithm(), GetParam());

  std::unique_ptr<Algorithm> restored = Make(GetParam(), *dtlz2, 999);  // seed is overwritten by the state
  ASSERT_TRUE(restored->RestoreState(state).ok());
  EXPECT_EQ(restored->PopulationDecisions(), original->PopulationDecisions());
  for (int g = 0; g < 5; ++g) {
    DecisionMatrix a = *original->Ask();
    DecisionMatrix b = *restored->Ask();
    ASSERT_EQ(a, b) << "generation " << g;
    ObjectiveMatrix f = *dtlz2->Evaluate(a);
    ASSERT_TRUE(original->Tell(a, Evaluations{f, {}}).ok());
    ASSERT_TRUE(restored->Tell(b, Evaluations{f, {}}).ok());
  }
  EXPECT_EQ(restored->PopulationDecisions(), original->PopulationDecisions());
  EXPECT_EQ(restored->PopulationObjectives(), original->PopulationObjectives());
}

TEST_P(SaveRestore, PendingBatchSurvives) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  std::unique_ptr<Algorithm> original = Make(GetParam(), *zdt1, 3);
  ASSERT_NE(original, nullptr);
  ASSERT_TRUE(RunGenerations(*original, *zdt1, 3).ok());
  const DecisionMatrix pending = *original->Ask();
  const neuroaction::proto::AlgorithmState state = RoundTrip(*original);
  std::unique_ptr<Algorithm> restored = Make(GetParam(), *zdt1, 3);
  ASSERT_TRUE(restored->RestoreState(state).ok());
  EXPECT_EQ(*restored->Ask(), pending);
  ObjectiveMatrix f = *zdt1->Evaluate(pending);
  ASSERT_TRUE(original->Tell(pending, Evaluations{f, {}}).ok());
  ASSERT_TRUE(restored->Tell(pending, Evaluations{f, {}}).ok());
  EXPECT_EQ(*restored->Ask(), *original->Ask());
}

TEST_P(SaveRestore, RejectsForeignOrMismatchedState) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  std::unique_ptr<Algorithm> algorithm = Make(GetParam(), *dtlz2, 1);
  ASSERT_NE(algorithm, nullptr);
  ASSERT_TRUE(RunGenerations(*algorithm, *dtlz2, 2).ok());
  neuroaction::proto::AlgorithmState state;
  ASSERT_TRUE(algorithm->SaveState(&state).ok());

  neuroaction::proto::AlgorithmState renamed = state;
  renamed.set_algorithm("something-else");
  EXPECT_EQ(algorithm->RestoreState(renamed).code(), absl::StatusCode::kInvalidArgument);

  neuroaction::proto::AlgorithmState bad_rng = state;
  bad_rng.set_rng_state("garbage");
  EXPECT_EQ(algorithm->RestoreState(bad_rng).code(), absl::StatusCode::kInvalidArgument);

  // A state from a problem with another number of variables.
  std::unique_ptr<TestProblem> wider = *MakeTestProblem("dtlz2", 3, 20);
  std::unique_ptr<Algorithm> other = Make(GetParam(), *wider, 1);
  EXPECT_EQ(other->RestoreState(state).code(), absl::StatusCode::kInvalidArgument);

  // The failed restores left the algorithm usable.
  EXPECT_TRUE(RunGenerations(*algorithm, *dtlz2, 1).ok());
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, SaveRestore,
                         ::testing::Values("nsga2", "nsga3", "moead", "moeadd", "hype"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace neuroaction::moea
