// A worker's per-candidate result on the wire and the coordinator's checks
// of it against the candidate it sent.
#include "common/wire/candidate_proto.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::wire {
namespace {

v1::Candidate Sent() {
  v1::Candidate candidate;
  candidate.set_id(42);
  candidate.add_decision(0.5);
  candidate.add_episode_seeds(5);
  candidate.add_episode_seeds(9);
  return candidate;
}

std::vector<problem::EpisodeOutcome> Episodes() {
  problem::EpisodeOutcome crash{.seed = 5, .steps = 3, .high_speed = 0.25, .right_lane = -0.0, .collision = 1,
                                .on_road = 3, .reward = 0.1 + 0.2, .crashed = true, .truncated = false};
  problem::EpisodeOutcome full{.seed = 9, .steps = 40, .high_speed = 17.000000000000004, .right_lane = 12.5,
                               .collision = 0, .on_road = 40, .reward = 31.3, .crashed = false, .truncated = true};
  return {crash, full};
}

v1::CandidateResult ThroughTheWire(const v1::CandidateResult& result) {
  std::string bytes;
  EXPECT_TRUE(result.SerializeToString(&bytes));
  v1::CandidateResult received;
  EXPECT_TRUE(received.ParseFromString(bytes));
  return received;
}

TEST(CandidateProto, ResultWithEpisodesRoundTripsExactly) {
  const Eigen::Vector3d objectives(-0.0, -1.0 / 3.0, std::numeric_limits<double>::denorm_min());
  const std::vector<problem::EpisodeOutcome> episodes = Episodes();
  absl::StatusOr<CandidateEvaluation> back =
      CandidateResultFromProto(ThroughTheWire(CandidateResultToProto(42, objectives, episodes)), Sent(), true);
  ASSERT_TRUE(back.ok()) << back.status();
  for (int k = 0; k < 3; ++k) EXPECT_EQ(std::bit_cast<uint64_t>(back->objectives[k]), std::bit_cast<uint64_t>(objectives[k]));
  EXPECT_EQ(back->episodes, episodes);
  EXPECT_TRUE(std::signbit(back->episodes[0].right_lane));
}

TEST(CandidateProto, ResultWithoutEpisodesCarriesNone) {
  const v1::CandidateResult result = CandidateResultToProto(42, Eigen::Vector3d(-1, -2, 0.5), {});
  EXPECT_EQ(result.episodes_size(), 0);
  absl::StatusOr<CandidateEvaluation> back = CandidateResultFromProto(result, Sent(), false);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->objectives, Eigen::Vector3d(-1, -2, 0.5));
  EXPECT_TRUE(back->episodes.empty());
}

TEST(CandidateProto, WorkerErrorComesBackAsInternalWithItsMessage) {
  const v1::CandidateResult result = CandidateErrorToProto(42, absl::InternalError("highway env at step 3: boom"));
  EXPECT_TRUE(result.objectives().empty());
  absl::StatusOr<CandidateEvaluation> back = CandidateResultFromProto(result, Sent(), false);
  EXPECT_EQ(back.status(), absl::InternalError("result for candidate 42: worker error: highway env at step 3: boom"));
}

TEST(CandidateProto, MalformedResultsAreDataLoss) {
  struct Case {
    std::function<void(v1::CandidateResult&)> apply;
    bool include_episodes;
    std::string error;
  };
  const std::vector<Case> cases = {
      {[](v1::CandidateResult& r) { r.set_id(43); }, true, "result for candidate 42: carries id 43, expected 42"},
      {[](v1::CandidateResult& r) { r.add_objectives(1); }, true, "result for candidate 42: 4 objectives, expected 3"},
      {[](v1::CandidateResult& r) { r.set_objectives(2, std::nan("")); }, true,
       "result for candidate 42: objective collision = nan, expected a finite number"},
      {[](v1::CandidateResult& r) { r.mutable_episodes()->RemoveLast(); }, true,
       "result for candidate 42: 1 episode outcomes, expected 2"},
      {[](v1::CandidateResult&) {}, false, "result for candidate 42: 2 episode outcomes, expected 0"},
      {[](v1::CandidateResult& r) { r.mutable_episodes(1)->set_seed(10); }, true,
       "result for candidate 42: episode 1 has seed 10, expected 9"},
      {[](v1::CandidateResult& r) { r.mutable_episodes(0)->set_steps(0); }, true,
       "result for candidate 42: episode of seed 5: steps = 0, expected at least one policy step"},
      {[](v1::CandidateResult& r) { r.mutable_episodes(1)->set_reward(HUGE_VAL); }, true,
       "result for candidate 42: episode of seed 9: reward = inf, expected a finite sum"},
      {[](v1::CandidateResult& r) { r.mutable_episodes(0)->set_truncated(true); }, true,
       "result for candidate 42: episode of seed 5: both crashed and truncated, expected at most one"},
  };
  for (const Case& c : cases) {
    v1::CandidateResult result = CandidateResultToProto(42, Eigen::Vector3d(-1, -2, 0.5), Episodes());
    c.apply(result);
    absl::StatusOr<CandidateEvaluation> back = CandidateResultFromProto(result, Sent(), c.include_episodes);
    EXPECT_EQ(back.status(), absl::DataLossError(c.error));
  }
}

}  // namespace
}  // namespace neuroaction::wire
