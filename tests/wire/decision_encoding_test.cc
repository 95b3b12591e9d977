// The packed-double encoding of decision vectors cannot change a result:
// every double (edge cases included) crosses a serialised EvaluateRequest bit
// for bit, and the policy decoded on the far side evaluates exactly as the
// original does.
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/policy/architecture.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/wire/candidate_proto.h"
#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::wire {
namespace {

std::vector<double> EdgeCases() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {0.0,
          -0.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min(),
          std::bit_cast<double>(uint64_t{0x000fffffffffffff}),  // largest subnormal
          std::bit_cast<double>(uint64_t{0x8000000000000001}),
          DBL_MIN,
          -DBL_MIN,
          DBL_MAX,
          -DBL_MAX,
          std::nextafter(1.0, 2.0),
          std::nextafter(1.0, 0.0),
          1e-300,
          -1e-310,
          0x1.921fb54442d18p+1,
          kInf,
          -kInf,
          std::bit_cast<double>(uint64_t{0x7ff8000000000001}),  // NaN with a payload
          std::bit_cast<double>(uint64_t{0xfff4000000000abc})};  // signalling-pattern NaN
}

// Serialises and parses `request` as gRPC would.
v1::EvaluateRequest ThroughTheWire(const v1::EvaluateRequest& request) {
  std::string bytes;
  EXPECT_TRUE(request.SerializeToString(&bytes));
  v1::EvaluateRequest received;
  EXPECT_TRUE(received.ParseFromString(bytes));
  return received;
}

bool SameBits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(DecisionEncoding, EdgeCaseAndRandomDoublesCrossBitForBit) {
  std::vector<double> values = EdgeCases();
  std::mt19937_64 rng(20261217);
  for (int i = 0; i < 4000; ++i) values.push_back(std::bit_cast<double>(rng()));  // any bit pattern
  Eigen::MatrixXd decisions(2, static_cast<Eigen::Index>(values.size()));
  for (size_t j = 0; j < values.size(); ++j) {
    decisions(0, static_cast<Eigen::Index>(j)) = values[j];
    decisions(1, static_cast<Eigen::Index>(j)) = values[values.size() - 1 - j];
  }
  v1::EvaluateRequest request;
  const std::vector<uint64_t> seeds = {7, 0xffffffffffffffffull};
  AddCandidate(11, decisions, 0, seeds, &request);
  AddCandidate(12, decisions, 1, seeds, &request);

  const v1::EvaluateRequest received = ThroughTheWire(request);
  ASSERT_EQ(received.candidates_size(), 2);
  EXPECT_TRUE(SameBits(DecisionView(received.candidates(0)), values));
  const Eigen::RowVectorXd second = decisions.row(1);
  EXPECT_TRUE(SameBits(DecisionView(received.candidates(1)), std::span<const double>(second.data(), values.size())));
  EXPECT_EQ(received.candidates(1).id(), 12u);
  EXPECT_EQ(std::vector<uint64_t>(received.candidates(0).episode_seeds().begin(),
                                  received.candidates(0).episode_seeds().end()),
            seeds);

  // Packed: 8 bytes a value plus a few bytes of tags and lengths, not text.
  EXPECT_LT(request.candidates(0).ByteSizeLong(), values.size() * 8 + 32);

  const v1::Candidate* both[] = {&received.candidates(0), &received.candidates(1)};
  const Eigen::MatrixXd matrix = DecisionMatrix(both, decisions.cols());
  EXPECT_EQ(std::memcmp(matrix.data(), decisions.data(), sizeof(double) * static_cast<size_t>(decisions.size())), 0);
}

TEST(DecisionEncoding, EvaluationOfTheDecodedVectorIsBitIdentical) {
  const problem::ProblemSpec spec = problem::testing::DefaultSpec();
  const int64_t dimension = policy::ParameterCount(spec.architecture);
  Eigen::MatrixXd decisions = problem::testing::UniformDecisions(1, dimension, 99);
  // Sprinkle in edge cases a policy can carry. The network runs in float32,
  // so the decoder rounds each value to the nearest float: 1 + 2^-24 lies
  // exactly halfway between two floats (ties to even: 1), one ulp above it
  // rounds up, so a single flipped bit on the wire would change the policy.
  const std::vector<double> edges = {-0.0, std::numeric_limits<double>::denorm_min(), -1e-310, DBL_MIN,
                                     1.0 + 0x1.0p-24, std::nextafter(1.0 + 0x1.0p-24, 2.0), 1e-300, FLT_MAX, -FLT_MAX};
  for (size_t k = 0; k < edges.size(); ++k) decisions(0, static_cast<Eigen::Index>(37 * k + 5)) = edges[k];

  v1::EvaluateRequest request;
  const std::vector<uint64_t> seeds = {3, 1234567};
  AddCandidate(1, decisions, 0, seeds, &request);
  const v1::EvaluateRequest received = ThroughTheWire(request);

  const Eigen::RowVectorXd original = decisions.row(0);
  const std::span<const double> original_view(original.data(), static_cast<size_t>(original.size()));
  absl::StatusOr<problem::PolicyEvaluation> here = problem::EvaluatePolicy(spec, original_view, seeds);
  absl::StatusOr<problem::PolicyEvaluation> there = problem::EvaluatePolicy(
      spec, DecisionView(received.candidates(0)),
      std::vector<uint64_t>(received.candidates(0).episode_seeds().begin(), received.candidates(0).episode_seeds().end()));
  ASSERT_TRUE(here.ok()) << here.status();
  ASSERT_TRUE(there.ok()) << there.status();
  EXPECT_TRUE(SameBits(std::span<const double>(here->objectives.data(), 3),
                       std::span<const double>(there->objectives.data(), 3)));
  EXPECT_EQ(here->episodes, there->episodes);
  // The comparison is between two real rollouts, not two empty results.
  EXPECT_GT(here->episodes[0].steps, 0);
}

}  // namespace
}  // namespace neuroaction::wire
