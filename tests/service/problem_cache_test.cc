// The worker's problem cache: found by hash, least recently used evicted,
// one evaluator per problem however often it is inserted.
#include "common/service/problem_cache.h"

#include "common/problem/problem_spec_hash.h"
#include "gtest/gtest.h"
#include "tests/problem/test_problem.h"

namespace neuroaction::service {
namespace {

problem::ProblemSpec SpecWithDuration(double duration) {
  problem::ProblemSpec spec = problem::testing::DefaultSpec();
  spec.env.duration = duration;
  return spec;
}

TEST(ProblemCache, KeepsTheMostRecentlyUsedProblems) {
  ProblemCache cache(2, 1);
  const problem::ProblemSpec a = SpecWithDuration(10), b = SpecWithDuration(20), c = SpecWithDuration(30);
  const std::string ha = problem::ProblemSpecHash(a), hb = problem::ProblemSpecHash(b), hc = problem::ProblemSpecHash(c);
  bool created = false;
  auto first = cache.Insert(ha, a, &created);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(created);
  EXPECT_EQ((*first)->evaluator->spec().env.duration, 10);
  auto again = cache.Insert(ha, a, &created);
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(created);
  EXPECT_EQ(again->get(), first->get()) << "one evaluator per problem";

  ASSERT_TRUE(cache.Insert(hb, b, &created).ok());
  EXPECT_NE(cache.Find(ha), nullptr);  // a is now the most recently used
  ASSERT_TRUE(cache.Insert(hc, c, &created).ok());
  EXPECT_EQ(cache.Find(hb), nullptr) << "b, the least recently used, makes room for c";
  EXPECT_EQ(cache.Find(ha).get(), first->get());
  EXPECT_EQ(cache.Find(hc)->evaluator->spec().env.duration, 30);
  EXPECT_EQ(cache.Find("fnv1a64:0000000000000000"), nullptr);
}

TEST(ProblemCache, AnEvictedProblemInUseLivesOnUntilReleased) {
  ProblemCache cache(1, 1);
  const problem::ProblemSpec a = SpecWithDuration(10), b = SpecWithDuration(20);
  bool created = false;
  std::shared_ptr<const CachedProblem> in_use = *cache.Insert(problem::ProblemSpecHash(a), a, &created);
  ASSERT_TRUE(cache.Insert(problem::ProblemSpecHash(b), b, &created).ok());
  EXPECT_EQ(cache.Find(problem::ProblemSpecHash(a)), nullptr);
  EXPECT_EQ(in_use->evaluator->spec().env.duration, 10);
  EXPECT_EQ(in_use.use_count(), 1);
}

}  // namespace
}  // namespace neuroaction::service
