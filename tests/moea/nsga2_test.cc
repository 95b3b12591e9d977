#include "common/moea/nsga2.h"

#include <cmath>

#include "common/metrics/hypervolume.h"
#include "common/metrics/pareto.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "gtest/gtest.h"

namespace neuroaction::moea {
namespace {

std::unique_ptr<Nsga2> MakeNsga2(const TestProblem& problem, int population, uint64_t seed) {
  Nsga2Params params;
  params.setup = SetupFor(problem, population, seed);
  absl::StatusOr<std::unique_ptr<Nsga2>> algorithm = Nsga2::Create(params);
  EXPECT_TRUE(algorithm.ok()) << algorithm.status();
  return *std::move(algorithm);
}

double FrontHypervolume(const ObjectiveMatrix& f, const Eigen::VectorXd& reference) {
  std::vector<int> nd = *metrics::NonDominatedIndices(f);
  metrics::PointSet front(static_cast<Eigen::Index>(nd.size()), f.cols());
  for (size_t i = 0; i < nd.size(); ++i) front.row(static_cast<Eigen::Index>(i)) = f.row(nd[i]);
  return *metrics::Hypervolume(front, reference);
}

TEST(Nsga2, Zdt1ReachesHypervolumeWithinOnePercentOfTrueFront) {
  std::unique_ptr<TestProblem> zdt1 = *MakeTestProblem("zdt1");
  const Eigen::Vector2d reference(1.1, 1.1);
  const double optimum = *zdt1->ParetoFrontHypervolume(reference);
  for (uint64_t seed : {1u, 2u}) {
    std::unique_ptr<Nsga2> nsga2 = MakeNsga2(*zdt1, 100, seed);
    ASSERT_TRUE(RunGenerations(*nsga2, *zdt1, 250).ok());
    const double hv = FrontHypervolume(nsga2->PopulationObjectives(), reference);
    EXPECT_GT(hv, 0.99 * optimum) << "seed " << seed << ": HV " << hv << " vs optimum " << optimum;
    EXPECT_EQ(nsga2->EvaluationCount(), 250 * 100);
    EXPECT_EQ(nsga2->PopulationDecisions().rows(), 100);
  }
}

TEST(Nsga2, SameSeedSameRunDifferentSeedDifferentRun) {
  std::unique_ptr<TestProblem> zdt2 = *MakeTestProblem("zdt2");
  std::unique_ptr<Nsga2> a = MakeNsga2(*zdt2, 20, 5), b = MakeNsga2(*zdt2, 20, 5), c = MakeNsga2(*zdt2, 20, 6);
  for (Nsga2* algorithm : {a.get(), b.get(), c.get()}) ASSERT_TRUE(RunGenerations(*algorithm, *zdt2, 10).ok());
  EXPECT_EQ(a->PopulationDecisions(), b->PopulationDecisions());
  EXPECT_NE(a->PopulationDecisions(), c->PopulationDecisions());
}

TEST(Nsga2, OffspringStayWithinBounds) {
  std::unique_ptr<TestProblem> zdt4 = *MakeTestProblem("zdt4");
  std::unique_ptr<Nsga2> nsga2 = MakeNsga2(*zdt4, 30, 3);
  const Bounds bounds = zdt4->VariableBounds();
  for (int g = 0; g < 20; ++g) {
    DecisionMatrix batch = *nsga2->Ask();
    ASSERT_EQ(batch.rows(), 30);
    for (Eigen::Index i = 0; i < batch.rows(); ++i) {
      ASSERT_TRUE((batch.row(i).transpose().array() >= bounds.lower.array()).all());
      ASSERT_TRUE((batch.row(i).transpose().array() <= bounds.upper.array()).all());
    }
    ASSERT_TRUE(nsga2->Tell(batch, Evaluations{*zdt4->Evaluate(batch), {}}).ok());
  }
}

// A population of feasible and infeasible points: after selection every
// feasible candidate outranks every infeasible one (constrained domination).
TEST(Nsga2, ConstrainedDominationPrefersFeasibleThenSmallerViolation) {
  Nsga2Params params;
  params.setup = AlgorithmSetup{Bounds{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)}, 2, 4, 1,
                                /*initial_population=*/{}};
  std::unique_ptr<Nsga2> nsga2 = *Nsga2::Create(params);
  DecisionMatrix initial = *nsga2->Ask();
  ObjectiveMatrix f(4, 2);
  f << 0.0, 0.0,  // best objectives, but infeasible
      1.0, 1.0,   // feasible, dominated by row 0 in objective space
      2.0, 0.5,   // feasible
      0.5, 0.5;   // infeasible, smaller violation than row 0
  Eigen::VectorXd violation(4);
  violation << 3.0, 0.0, 0.0, 1.0;
  ASSERT_TRUE(nsga2->Tell(initial, Evaluations{f, violation}).ok());
  ASSERT_EQ(nsga2->Ranks().size(), 4u);
  // Population rows are stored front by front: the two feasible rows, then
  // violation 1, then violation 3 (despite its ideal objectives).
  const Eigen::VectorXd& v = nsga2->PopulationViolations();
  for (int i = 0; i < 4; ++i) {
    const int expected_rank = v[i] == 0.0 ? 0 : (v[i] == 1.0 ? 1 : 2);
    EXPECT_EQ(nsga2->Ranks()[static_cast<size_t>(i)], expected_rank) << "row " << i << " violation " << v[i];
  }
  EXPECT_EQ(v[3], 3.0);

  // Offspring all feasible and good: the infeasible members are dropped first.
  DecisionMatrix children = *nsga2->Ask();
  ObjectiveMatrix fc(4, 2);
  fc << 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0;
  ASSERT_TRUE(nsga2->Tell(children, Evaluations{fc, Eigen::VectorXd::Zero(4)}).ok());
  EXPECT_EQ((nsga2->PopulationViolations().array() > 0.0).count(), 0);
}

TEST(Nsga2, RejectsBadInput) {
  Nsga2Params params;
  params.setup = AlgorithmSetup{Bounds{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)}, 2, 10, 1,
                                /*initial_population=*/{}};
  params.setup.population_size = 0;
  EXPECT_EQ(Nsga2::Create(params).status().code(), absl::StatusCode::kInvalidArgument);
  params.setup.population_size = 10;
  params.setup.bounds.lower[1] = 2.0;
  absl::Status inverted = Nsga2::Create(params).status();
  EXPECT_EQ(inverted.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(inverted.message().find("exceeds its upper bound"), absl::string_view::npos);
  params.setup.bounds.lower[1] = 0.0;
  params.crossover.distribution_index = -1.0;
  EXPECT_EQ(Nsga2::Create(params).status().code(), absl::StatusCode::kInvalidArgument);
  params.crossover.distribution_index = 20.0;

  std::unique_ptr<Nsga2> nsga2 = *Nsga2::Create(params);
  EXPECT_EQ(nsga2->Tell(DecisionMatrix::Zero(10, 2), Evaluations{ObjectiveMatrix::Zero(10, 2), {}}).code(),
            absl::StatusCode::kFailedPrecondition);
  DecisionMatrix batch = *nsga2->Ask();
  EXPECT_EQ(*nsga2->Ask(), batch);  // pending batch is repeated
  EXPECT_EQ(nsga2->Tell(batch, Evaluations{ObjectiveMatrix::Zero(10, 3), {}}).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(nsga2->Tell(batch, Evaluations{ObjectiveMatrix::Zero(9, 2), {}}).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(nsga2->Tell(batch.topRows(9), Evaluations{ObjectiveMatrix::Zero(9, 2), {}}).code(),
            absl::StatusCode::kInvalidArgument);
  ObjectiveMatrix with_nan = ObjectiveMatrix::Zero(10, 2);
  with_nan(4, 1) = std::nan("");
  absl::Status nan_status = nsga2->Tell(batch, Evaluations{with_nan, {}});
  EXPECT_EQ(nan_status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(nan_status.message().find("candidate 4"), absl::string_view::npos) << nan_status;
  DecisionMatrix other = batch;
  other(0, 0) = other(0, 0) == 0.5 ? 0.25 : 0.5;
  EXPECT_EQ(nsga2->Tell(other, Evaluations{ObjectiveMatrix::Zero(10, 2), {}}).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(nsga2->Tell(batch, Evaluations{ObjectiveMatrix::Zero(10, 2), Eigen::VectorXd::Zero(3)}).code(),
            absl::StatusCode::kInvalidArgument);
  // After all those rejections the batch is still pending and can be told.
  EXPECT_TRUE(nsga2->Tell(batch, Evaluations{ObjectiveMatrix::Zero(10, 2), {}}).ok());
}

}  // namespace
}  // namespace neuroaction::moea
