#include "common/moea/nsga3.h"

#include <algorithm>
#include <cmath>

#include "common/metrics/inverted_generational_distance.h"
#include "common/metrics/pareto.h"
#include "common/moea/hyperplane_normalization.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "common/moea/reference_directions.h"
#include "gtest/gtest.h"

namespace neuroaction::moea {
namespace {

metrics::PointSet NonDominated(const ObjectiveMatrix& f) {
  std::vector<int> nd = *metrics::NonDominatedIndices(f);
  metrics::PointSet front(static_cast<Eigen::Index>(nd.size()), f.cols());
  for (size_t i = 0; i < nd.size(); ++i) front.row(static_cast<Eigen::Index>(i)) = f.row(nd[i]);
  return front;
}

TEST(Nsga3, DefaultReferenceDirectionsFollowPopulation) {
  Nsga3Params params;
  params.setup = AlgorithmSetup{Bounds{Eigen::VectorXd::Zero(12), Eigen::VectorXd::Ones(12)}, 3, 92, 1,
                                /*initial_population=*/{}};
  std::unique_ptr<Nsga3> nsga3 = *Nsga3::Create(params);
  EXPECT_EQ(nsga3->ReferenceDirections().rows(), 91);
  EXPECT_EQ(nsga3->PopulationSize(), 92);
  params.setup.population_size = 50;
  EXPECT_EQ((*Nsga3::Create(params))->ReferenceDirections().rows(), 45);
}

// Deb & Jain 2014, Table III protocol for DTLZ2 (M = 3, N = 92, 250
// generations): IGD to the 91 targeted points best / median / worst
// 1.262e-3 / 1.357e-3 / 2.114e-3 over 20 runs. Each of our runs must beat
// the paper's worst.
TEST(Nsga3, Dtlz2ThreeObjectivesReachesPaperIgd) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  for (uint64_t seed : {1u, 2u}) {
    Nsga3Params params;
    params.setup = SetupFor(*dtlz2, 92, seed);
    std::unique_ptr<Nsga3> nsga3 = *Nsga3::Create(params);
    ASSERT_TRUE(RunGenerations(*nsga3, *dtlz2, 250).ok());
    const Eigen::MatrixXd targets = *dtlz2->TargetedPoints(nsga3->ReferenceDirections());
    const double igd = *metrics::InvertedGenerationalDistance(NonDominated(nsga3->PopulationObjectives()), targets);
    EXPECT_LT(igd, 2.114e-3) << "seed " << seed;
    // One solution per reference line: the population spreads over the whole front.
    const NicheAssociation association =
        AssociateWithReferenceLines(nsga3->PopulationObjectives(), nsga3->ReferenceDirections(),
                                    Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3));
    std::vector<int> niches = association.niche;
    std::sort(niches.begin(), niches.end());
    niches.erase(std::unique(niches.begin(), niches.end()), niches.end());
    EXPECT_EQ(niches.size(), 91u) << "seed " << seed;
  }
}

TEST(HyperplaneNormalization, RecoversInterceptsOfAScaledFront) {
  // Points on the plane f1/2 + f2/4 + f3/8 = 1 shifted by (1, 1, 1): the
  // extremes are the scaled unit vectors and the nadir is ideal + (2, 4, 8).
  Eigen::MatrixXd w = *DasDennisDirections(6, 3);
  ObjectiveMatrix f(w.rows(), 3);
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    f(i, 0) = 1.0 + 2.0 * w(i, 0);
    f(i, 1) = 1.0 + 4.0 * w(i, 1);
    f(i, 2) = 1.0 + 8.0 * w(i, 2);
  }
  std::vector<int> front(static_cast<size_t>(w.rows()));
  for (size_t i = 0; i < front.size(); ++i) front[i] = static_cast<int>(i);
  HyperplaneNormalization normalization(3, 1e-3);
  normalization.Update(f, front);
  EXPECT_TRUE(normalization.IdealPoint().isApprox(Eigen::Vector3d(1, 1, 1)));
  EXPECT_NEAR(normalization.NadirPoint()[0], 3.0, 1e-9);
  EXPECT_NEAR(normalization.NadirPoint()[1], 5.0, 1e-9);
  EXPECT_NEAR(normalization.NadirPoint()[2], 9.0, 1e-9);
}

TEST(HyperplaneNormalization, FallsBackToWorstOfFrontWhenDegenerate) {
  // All points on one line: the extreme points coincide, the system is singular.
  ObjectiveMatrix f(3, 3);
  f << 0.0, 1.0, 1.0,  //
      0.5, 0.5, 0.5,   //
      1.0, 0.0, 0.0;
  HyperplaneNormalization normalization(3, 1e-3);
  normalization.Update(f, {0, 1, 2});
  EXPECT_TRUE(normalization.NadirPoint().isApprox(Eigen::Vector3d(1, 1, 1))) << normalization.NadirPoint();
}

TEST(HyperplaneNormalization, BetterConvergedExtremeReplacesStaleOneOnlyWithAsfThreshold) {
  // Generation 1: a poorly converged point almost exactly on axis 1.
  ObjectiveMatrix first(3, 3);
  first << 1.5, 1e-9, 1e-9,  //
      1e-9, 1.0, 1e-9,       //
      1e-9, 1e-9, 1.0;
  // Generation 2: a better converged point slightly off axis 1.
  ObjectiveMatrix second(3, 3);
  second << 1.0, 1e-5, 1e-5,  //
      1e-9, 1.0, 1e-9,        //
      1e-9, 1e-9, 1.0;
  HyperplaneNormalization plain(3, 0.0), guarded(3, 1e-3);
  for (HyperplaneNormalization* n : {&plain, &guarded}) {
    n->Update(first, {0, 1, 2});
    n->Update(second, {0, 1, 2});
  }
  EXPECT_EQ(plain.ExtremePoints()(0, 0), 1.5);  // the 1e6 weight on 1e-5 beats 1.5
  EXPECT_EQ(guarded.ExtremePoints()(0, 0), 1.0);
  EXPECT_NEAR(guarded.NadirPoint()[0], 1.0, 1e-4);
}

TEST(ReferenceLineAssociation, PicksNearestLine) {
  Eigen::MatrixXd directions(2, 2);
  directions << 1.0, 0.0, 0.5, 0.5;
  ObjectiveMatrix f(3, 2);
  f << 2.0, 0.1,  //
      1.0, 1.2,   //
      0.1, 3.0;
  NicheAssociation association = AssociateWithReferenceLines(f, directions, Eigen::Vector2d(0, 0),
                                                             Eigen::Vector2d(1, 1));
  EXPECT_EQ(association.niche, (std::vector<int>{0, 1, 1}));
  EXPECT_NEAR(association.distance[0], 0.1, 1e-12);
  EXPECT_NEAR(association.distance[1], 0.2 / std::sqrt(2.0), 1e-12);
}

TEST(Nsga3, RejectsBadInput) {
  Nsga3Params params;
  params.setup = AlgorithmSetup{Bounds{Eigen::VectorXd::Zero(4), Eigen::VectorXd::Ones(4)}, 3, 20, 1,
                                /*initial_population=*/{}};
  params.reference_directions = Eigen::MatrixXd::Ones(5, 2);
  EXPECT_EQ(Nsga3::Create(params).status().code(), absl::StatusCode::kInvalidArgument);
  params.reference_directions = -Eigen::MatrixXd::Ones(5, 3);
  EXPECT_EQ(Nsga3::Create(params).status().code(), absl::StatusCode::kInvalidArgument);
  params.reference_directions.resize(0, 0);
  params.setup.population_size = 2;  // fewer than the 3 axis directions
  EXPECT_EQ(Nsga3::Create(params).status().code(), absl::StatusCode::kInvalidArgument);
  params.setup.population_size = 20;
  std::unique_ptr<Nsga3> nsga3 = *Nsga3::Create(params);
  DecisionMatrix batch = *nsga3->Ask();
  EXPECT_EQ(nsga3->Tell(batch, Evaluations{ObjectiveMatrix::Zero(20, 2), {}}).code(),
            absl::StatusCode::kInvalidArgument);
  ObjectiveMatrix with_inf = ObjectiveMatrix::Zero(20, 3);
  with_inf(0, 0) = INFINITY;
  EXPECT_EQ(nsga3->Tell(batch, Evaluations{with_inf, {}}).code(), absl::StatusCode::kInvalidArgument);
  Eigen::VectorXd negative = Eigen::VectorXd::Zero(20);
  negative[3] = -1.0;
  EXPECT_EQ(nsga3->Tell(batch, Evaluations{ObjectiveMatrix::Zero(20, 3), negative}).code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace neuroaction::moea
