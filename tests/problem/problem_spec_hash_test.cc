// The problem's content hash: pinned, so that a change of the canonical
// encoding (problem_spec_hash.h) is deliberate. Its sensitivity to every
// field is checked with the wire round trip (tests/wire).
#include "common/problem/problem_spec_hash.h"

#include <string>

#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::problem {
namespace {

using testing::DefaultSpec;

// The hash is pinned: a change of the canonical encoding (or of the default
// problem) must be deliberate, since run stores and caches key on it.
TEST(ProblemSpecHash, DefaultProblemHashIsStable) {
  EXPECT_EQ(ProblemSpecHash(DefaultSpec()), "fnv1a64:a3223be31ffad018");
  const std::string bytes = CanonicalProblemSpecBytes(DefaultSpec());
  EXPECT_EQ(bytes.substr(0, 4 + 25), std::string("\x19\0\0\0neuroaction.ProblemSpec/1", 29));
}

TEST(ProblemSpecHash, DistinguishesMinusZeroFromZero) {
  ProblemSpec positive = DefaultSpec();
  ProblemSpec negative = DefaultSpec();
  positive.env.lane_change_reward = 0.0;
  negative.env.lane_change_reward = -0.0;
  EXPECT_NE(ProblemSpecHash(positive), ProblemSpecHash(negative));
}

// Runs and evaluators compare problems through the hash, so a difference
// in any field (here the activation) is caught, and the message names both.
TEST(CheckSameProblem, NamesBothHashesWhenTheProblemsDiffer) {
  const ProblemSpec run = DefaultSpec();
  ProblemSpec evaluated = DefaultSpec();
  EXPECT_TRUE(CheckSameProblem(run, evaluated, "loop").ok());
  evaluated.architecture.activation = policy::Activation::kRelu;
  const absl::Status status = CheckSameProblem(run, evaluated, "loop");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "loop: the evaluator's problem " + ProblemSpecHash(evaluated) + " differs from the run's " +
                                  ProblemSpecHash(run));
}

}  // namespace
}  // namespace neuroaction::problem
