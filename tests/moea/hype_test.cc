#include "common/moea/hype.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "common/metrics/hypervolume.h"
#include "common/metrics/pareto.h"
#include "common/moea/front_quality.h"
#include "common/moea/hype_fitness.h"
#include "common/moea/problem_runner.h"
#include "common/moea/problems.h"
#include "gtest/gtest.h"
#include "tests/moea/continuation.h"

namespace neuroaction::moea {
namespace {

// `count` mutually non-dominated points on the positive unit sphere octant.
Eigen::MatrixXd SpherePoints(int count, int objectives, uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd points(count, objectives);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < objectives; ++k) points(i, k) = rng.Uniform(0.05, 1.0);
    points.row(i) /= points.row(i).norm();
  }
  return points;
}

TEST(HypeFitness, AlphaWeightsFollowThePaper) {
  // k = 1: only regions dominated by a single point count, fully.
  std::vector<double> alpha = HypeAlpha(5, 1);
  EXPECT_DOUBLE_EQ(alpha[1], 1.0);
  for (int c = 2; c <= 5; ++c) EXPECT_EQ(alpha[c], 0.0);
  // k = n: a region dominated by c points is shared equally, 1 / c each.
  alpha = HypeAlpha(5, 5);
  for (int c = 1; c <= 5; ++c) EXPECT_DOUBLE_EQ(alpha[c], 1.0 / c);
  // n = 4, k = 2: alpha_2 = (1/2) (k - 1) / (n - 1) = 1/6.
  alpha = HypeAlpha(4, 2);
  EXPECT_DOUBLE_EQ(alpha[1], 1.0);
  EXPECT_DOUBLE_EQ(alpha[2], 1.0 / 6.0);
  EXPECT_EQ(alpha[3], 0.0);
}

TEST(HypeFitness, ExactMatchesHandComputedTwoPointExample) {
  // (1,3) and (3,1) with r = (4,4): each dominates 2 alone and shares the
  // unit square [3,4]^2. k = 1: 2 each; k = 2: 2 + 1/2.
  Eigen::MatrixXd points(2, 2);
  points << 1, 3, 3, 1;
  const Eigen::Vector2d reference(4, 4);
  std::vector<double> k1 = *HypeFitnessExact(points, reference, 1);
  EXPECT_DOUBLE_EQ(k1[0], 2.0);
  EXPECT_DOUBLE_EQ(k1[1], 2.0);
  std::vector<double> k2 = *HypeFitnessExact(points, reference, 2);
  EXPECT_DOUBLE_EQ(k2[0], 2.5);
  EXPECT_DOUBLE_EQ(k2[1], 2.5);
}

TEST(HypeFitness, ExactWithKOneEqualsExclusiveContributions) {
  for (int objectives : {2, 3, 4}) {
    const Eigen::MatrixXd points = SpherePoints(12, objectives, 7 + objectives);
    const Eigen::VectorXd reference = Eigen::VectorXd::Constant(objectives, 1.2);
    const std::vector<double> fitness = *HypeFitnessExact(points, reference, 1);
    const std::vector<double> contributions = *metrics::HypervolumeContributions(points, reference);
    for (int i = 0; i < points.rows(); ++i) {
      EXPECT_NEAR(fitness[i], contributions[i], 1e-12) << objectives << " objectives, point " << i;
    }
  }
}

TEST(HypeFitness, ExactWithKEqualToSizeSumsToHypervolume) {
  for (int objectives : {2, 3, 4}) {
    Eigen::MatrixXd points = SpherePoints(10, objectives, 3);
    points.row(9) = points.row(2) * 1.05;  // a dominated point shares regions too
    const Eigen::VectorXd reference = Eigen::VectorXd::Constant(objectives, 1.1);
    const std::vector<double> fitness = *HypeFitnessExact(points, reference, 10);
    const double sum = std::accumulate(fitness.begin(), fitness.end(), 0.0);
    EXPECT_NEAR(sum, *metrics::Hypervolume(points, reference), 1e-12) << objectives << " objectives";
    EXPECT_GT(fitness[9], 0.0);
    EXPECT_LT(fitness[9], fitness[2]);
  }
}

TEST(HypeFitness, PointsOutsideTheReferenceBoxGetZeroButStillCount) {
  Eigen::MatrixXd points(3, 2);
  points << 1, 3, 3, 1, 5, 0.5;  // the third lies beyond r_1 = 4
  const Eigen::Vector2d reference(4, 4);
  const std::vector<double> k2 = *HypeFitnessExact(points, reference, 2);
  EXPECT_EQ(k2[2], 0.0);
  // |P| = 3 enters alpha_2 = (1/2)(1/2): the shared square gives 1/4 each.
  EXPECT_DOUBLE_EQ(k2[0], 2.25);
}

TEST(HypeFitness, MonteCarloAgreesWithExact) {
  const Eigen::MatrixXd points = SpherePoints(15, 3, 11);
  const Eigen::VectorXd reference = Eigen::VectorXd::Constant(3, 1.1);
  for (int k : {1, 4, 15}) {
    const std::vector<double> exact = *HypeFitnessExact(points, reference, k);
    Rng rng(5);
    const std::vector<double> sampled = *HypeFitnessSampled(points, reference, k, 400000, rng);
    const double total = std::accumulate(exact.begin(), exact.end(), 0.0);
    for (int i = 0; i < points.rows(); ++i) {
      // Standard error of 400k samples over the box is ~1e-3 of its volume.
      EXPECT_NEAR(sampled[i], exact[i], 0.02 * total + 1e-3) << "k " << k << ", point " << i;
    }
  }
}

TEST(HypeFitness, GreedyReductionMatchesRepeatedExactRemoval) {
  const Eigen::MatrixXd points = SpherePoints(14, 3, 21);
  const Eigen::VectorXd reference = Eigen::VectorXd::Constant(3, 1.1);
  const int keep = 6;
  // The paper's loop written out with fresh exact fitness each step.
  std::vector<int> expected(14);
  std::iota(expected.begin(), expected.end(), 0);
  while (static_cast<int>(expected.size()) > keep) {
    Eigen::MatrixXd subset(static_cast<Eigen::Index>(expected.size()), 3);
    for (size_t i = 0; i < expected.size(); ++i) subset.row(static_cast<Eigen::Index>(i)) = points.row(expected[i]);
    const std::vector<double> f = *HypeFitnessExact(subset, reference, static_cast<int>(expected.size()) - keep);
    expected.erase(expected.begin() + (std::min_element(f.begin(), f.end()) - f.begin()));
  }
  Rng rng(1);
  HypeFitnessOptions exact{HypeFitnessMethod::kExact, 10000};
  EXPECT_EQ(*HypeGreedyReduce(points, reference, keep, exact, rng), expected);
  // Sampling with many samples makes the same choices on this well-spread set.
  HypeFitnessOptions sampled{HypeFitnessMethod::kMonteCarlo, 2000000};
  EXPECT_EQ(*HypeGreedyReduce(points, reference, keep, sampled, rng), expected);
}

// I_h^k straight from the definition: every cell of the grid spanned by the
// points' coordinates and the reference point is dominated by a known set T
// of points and adds alpha_|T| * volume to each of them.
std::vector<double> FitnessFromCells(const Eigen::MatrixXd& points, const Eigen::VectorXd& reference, int k) {
  const int n = static_cast<int>(points.rows());
  const int objectives = static_cast<int>(points.cols());
  std::vector<std::vector<double>> grid(objectives);
  for (int j = 0; j < objectives; ++j) {
    for (int i = 0; i < n; ++i) {
      if (points(i, j) < reference(j)) grid[j].push_back(points(i, j));
    }
    grid[j].push_back(reference(j));
    std::sort(grid[j].begin(), grid[j].end());
    grid[j].erase(std::unique(grid[j].begin(), grid[j].end()), grid[j].end());
  }
  const std::vector<double> alpha = HypeAlpha(n, k);
  std::vector<double> fitness(static_cast<size_t>(n), 0.0);
  std::vector<int> cell(static_cast<size_t>(objectives), 0);
  while (true) {
    bool inside = true;
    double volume = 1.0;
    for (int j = 0; j < objectives && inside; ++j) {
      inside = cell[j] + 1 < static_cast<int>(grid[j].size());
      if (inside) volume *= grid[j][cell[j] + 1] - grid[j][cell[j]];
    }
    if (inside) {
      std::vector<int> dominators;
      for (int i = 0; i < n; ++i) {
        bool dominates = true;
        for (int j = 0; j < objectives; ++j) dominates = dominates && points(i, j) <= grid[j][cell[j]];
        if (dominates) dominators.push_back(i);
      }
      if (!dominators.empty() && static_cast<int>(dominators.size()) <= k) {
        for (int i : dominators) fitness[i] += alpha[dominators.size()] * volume;
      }
    }
    int j = 0;
    for (; j < objectives; ++j) {
      if (++cell[j] + 1 < static_cast<int>(grid[j].size())) break;
      cell[j] = 0;
    }
    if (j == objectives) return fitness;
  }
}

// Coordinates on a coarse lattice, so that ties, duplicates, dominated points
// and points on or beyond the reference point all occur.
TEST(HypeFitness, ExactMatchesTheDefinitionOnTiesDuplicatesAndDominatedPoints) {
  Rng rng(5);
  for (int trial = 0; trial < 400; ++trial) {
    const int objectives = 2 + trial % 2;
    const int n = 1 + rng.UniformInt(8);
    Eigen::MatrixXd points(n, objectives);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < objectives; ++j) points(i, j) = rng.UniformInt(6) / 5.0;
    }
    Eigen::VectorXd reference = Eigen::VectorXd::Constant(objectives, 1.1);
    if (trial % 3 == 0) reference(0) = 0.6;
    const int k = 1 + rng.UniformInt(n);
    const std::vector<double> exact = *HypeFitnessExact(points, reference, k);
    const std::vector<double> expected = FitnessFromCells(points, reference, k);
    for (int i = 0; i < n; ++i) {
      ASSERT_NEAR(exact[i], expected[i], 1e-12) << "trial " << trial << " point " << i << " k " << k;
    }
  }
}

TEST(HypeFitness, RejectsBadInput) {
  Eigen::MatrixXd points(2, 2);
  points << 1, 3, 3, 1;
  Rng rng(1);
  EXPECT_EQ(HypeFitnessExact(points, Eigen::Vector3d(4, 4, 4), 1).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(HypeFitnessExact(points, Eigen::Vector2d(4, 4), 3).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(HypeFitnessExact(points, Eigen::Vector2d(4, 4), 0).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(HypeFitnessSampled(points, Eigen::Vector2d(4, 4), 1, 0, rng).status().code(),
            absl::StatusCode::kInvalidArgument);
  points(0, 1) = std::nan("");
  EXPECT_EQ(HypeFitnessExact(points, Eigen::Vector2d(4, 4), 1).status().code(), absl::StatusCode::kInvalidArgument);
}

std::unique_ptr<Hype> MakeHype(HypeParams params) {
  absl::StatusOr<std::unique_ptr<Hype>> hype = Hype::Create(params);
  EXPECT_TRUE(hype.ok()) << hype.status();
  return *std::move(hype);
}

double FrontHypervolume(const ObjectiveMatrix& f, const Eigen::VectorXd& reference) {
  std::vector<int> nd = *metrics::NonDominatedIndices(f);
  metrics::PointSet front(static_cast<Eigen::Index>(nd.size()), f.cols());
  for (size_t i = 0; i < nd.size(); ++i) front.row(static_cast<Eigen::Index>(i)) = f.row(nd[i]);
  return *metrics::Hypervolume(front, reference);
}

// DTLZ2, 3 objectives, 92 individuals, 250 generations. With the
// reference point of the measurement, HypE maximises exactly what is
// measured and beats the HV of the 91 evenly spread targeted points
// (0.7449); 0.92 of the continuous optimum 1.331 - pi/6 is 0.7428.
TEST(Hype, Dtlz2WithTheMeasuredReferencePointReachesNinetyTwoPercentOfOptimalHypervolume) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  const Eigen::Vector3d reference(1.1, 1.1, 1.1);
  const double optimum = 1.331 - M_PI / 6.0;
  EXPECT_NEAR(*dtlz2->ParetoFrontHypervolume(reference), optimum, 1e-9);
  HypeParams params;
  params.setup = SetupFor(*dtlz2, 92, 1);
  params.reference_point = reference;
  std::unique_ptr<Hype> hype = MakeHype(params);
  ASSERT_TRUE(RunGenerations(*hype, *dtlz2, 250).ok());
  const double hv = FrontHypervolume(hype->PopulationObjectives(), reference);
  EXPECT_GT(hv, 0.92 * optimum) << "HV " << hv;
  EXPECT_EQ(hype->EvaluationCount(), 250 * 92);
}

// Default (adaptive) reference point: the run still converges and spreads;
// measured at (1.1, 1.1, 1.1) it reaches 0.90 of the optimum.
TEST(Hype, Dtlz2WithAdaptiveReferencePointReachesNinetyPercentOfOptimalHypervolume) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  HypeParams params;
  params.setup = SetupFor(*dtlz2, 92, 2);
  std::unique_ptr<Hype> hype = MakeHype(params);
  ASSERT_TRUE(RunGenerations(*hype, *dtlz2, 150).ok());
  const double hv = FrontHypervolume(hype->PopulationObjectives(), Eigen::Vector3d(1.1, 1.1, 1.1));
  EXPECT_GT(hv, 0.90 * (1.331 - M_PI / 6.0)) << "HV " << hv;
  // The adaptive point lies beyond the population's nadir.
  const ObjectiveMatrix& f = hype->PopulationObjectives();
  for (int k = 0; k < 3; ++k) EXPECT_GT(hype->ReferencePoint()[k], f.col(k).maxCoeff());
}

// Default parameters on ZDT1 and ZDT3 (N = 100, 250 generations, the
// NSGA-II protocol): the front's ends must survive the converging phase.
// With the reference point 0.2 of the range beyond the nadir they did not:
// ZDT1 seed 1 ended with f1 <= 0.49 (HV 0.866 of the true front's), ZDT3
// lost its last segment (f1 in [0.82, 0.85], HV 0.818) in seeds 1, 2, 4
// and the one before it in seed 5. 100 evenly spaced optimal points reach
// 0.994 (ZDT1) and 0.998 (ZDT3).
void ExpectWholeFront(const std::string& name, int seed) {
  std::unique_ptr<TestProblem> problem = *MakeTestProblem(name);
  HypeParams params;
  params.setup = SetupFor(*problem, 100, seed);
  std::unique_ptr<Hype> hype = MakeHype(params);
  ASSERT_TRUE(RunGenerations(*hype, *problem, 250).ok());
  const ObjectiveMatrix& f = hype->PopulationObjectives();
  const double far_end = name == "zdt3" ? 0.82 : 0.95;  // start of ZDT3's last segment
  EXPECT_GT(f.col(0).maxCoeff(), far_end) << name << " seed " << seed;
  absl::StatusOr<FrontQuality> quality = AssessFront(*problem, f, *IgdReferenceFront(*problem));
  ASSERT_TRUE(quality.ok()) << quality.status();
  EXPECT_GT(quality->hypervolume / quality->front_hypervolume, 0.99) << name << " seed " << seed;
}

TEST(Hype, Zdt1KeepsBothEndsOfTheFront) {
  for (int seed = 1; seed <= 3; ++seed) ExpectWholeFront("zdt1", seed);
}

TEST(Hype, Zdt3KeepsEveryFrontSegment) {
  for (int seed = 1; seed <= 5; ++seed) ExpectWholeFront("zdt3", seed);
}

TEST(Hype, InitialPopulationRuleFixesTheReferencePointOnce) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  HypeParams params;
  params.setup = SetupFor(*dtlz2, 20, 4);
  params.reference_rule = HypeReferenceRule::kInitialPopulation;
  std::unique_ptr<Hype> hype = MakeHype(params);
  ASSERT_TRUE(RunGenerations(*hype, *dtlz2, 1).ok());
  const ObjectiveMatrix f = hype->PopulationObjectives();
  const Eigen::VectorXd nadir = f.colwise().maxCoeff().transpose();
  const Eigen::VectorXd ideal = f.colwise().minCoeff().transpose();
  const Eigen::VectorXd expected = nadir + 0.2 * (nadir - ideal);  // three objectives
  EXPECT_TRUE(hype->ReferencePoint().isApprox(expected, 1e-15));
  ASSERT_TRUE(RunGenerations(*hype, *dtlz2, 5).ok());
  EXPECT_EQ(hype->ReferencePoint(), expected);
}

TEST(Hype, SaveRestoreContinuesBitIdentically) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  HypeParams params;
  params.setup = SetupFor(*dtlz2, 30, 9);
  params.fitness.samples = 3000;  // fronts of up to 60 points: sampling is used
  std::unique_ptr<Hype> original = MakeHype(params);
  ASSERT_TRUE(RunGenerations(*original, *dtlz2, 12).ok());
  ASSERT_TRUE(original->Ask().ok());  // a pending batch travels too
  neuroaction::proto::AlgorithmState state;
  ASSERT_TRUE(original->SaveState(&state).ok());
  std::unique_ptr<Hype> restored = MakeHype(params);
  ASSERT_TRUE(restored->RestoreState(state).ok());
  testing::ExpectIdenticalContinuation(*original, *restored, *dtlz2, 8);
  EXPECT_EQ(original->ReferencePoint(), restored->ReferencePoint());
}

TEST(Hype, FeasibleSolutionsSurviveBeforeInfeasibleOnes) {
  HypeParams params;
  params.setup = AlgorithmSetup{Bounds{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)}, 2, 3, 1,
                                /*initial_population=*/{}};
  std::unique_ptr<Hype> hype = MakeHype(params);
  const DecisionMatrix initial = *hype->Ask();
  ObjectiveMatrix f(3, 2);
  f << 1, 1, 2, 2, 3, 3;
  ASSERT_TRUE(hype->Tell(initial, Evaluations{f, Eigen::Vector3d(0, 0, 0)}).ok());
  const DecisionMatrix offspring = *hype->Ask();
  ObjectiveMatrix g(3, 2);
  g << 0, 0, 0.5, 0.5, 4, 4;  // the two best are infeasible
  ASSERT_TRUE(hype->Tell(offspring, Evaluations{g, Eigen::Vector3d(1, 2, 0)}).ok());
  EXPECT_EQ(hype->PopulationViolations().maxCoeff(), 0.0);
  EXPECT_EQ(hype->PopulationObjectives().rows(), 3);
}

TEST(Hype, RejectsBadParameters) {
  std::unique_ptr<TestProblem> dtlz2 = *MakeTestProblem("dtlz2", 3);
  HypeParams params;
  params.setup = SetupFor(*dtlz2, 20, 1);
  HypeParams bad = params;
  bad.fitness.samples = 0;
  EXPECT_EQ(Hype::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = params;
  bad.reference_point = Eigen::Vector2d(1, 1);
  EXPECT_EQ(Hype::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = params;
  bad.reference_margin = 0.0;
  EXPECT_EQ(Hype::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = params;
  bad.setup.population_size = 1;
  EXPECT_EQ(Hype::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = params;
  bad.crossover.probability = 1.5;
  EXPECT_EQ(Hype::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);

  std::unique_ptr<Hype> hype = MakeHype(params);
  neuroaction::proto::AlgorithmState state;
  state.set_algorithm("moead");
  EXPECT_EQ(hype->RestoreState(state).code(), absl::StatusCode::kInvalidArgument);
  const DecisionMatrix batch = *hype->Ask();
  ObjectiveMatrix f = *dtlz2->Evaluate(batch);
  f(3, 1) = std::nan("");
  EXPECT_EQ(hype->Tell(batch, Evaluations{f, {}}).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace neuroaction::moea
