#include "coordinator/episode_chunks.h"

#include <vector>

#include "common/problem/objectives.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

std::vector<size_t> Sizes(const std::vector<EpisodeChunk>& chunks) {
  std::vector<size_t> sizes;
  for (const EpisodeChunk& chunk : chunks) sizes.push_back(chunk.seeds);
  return sizes;
}

TEST(EpisodeChunksTest, RowsAreCutIntoTheFewestEvenChunksInSeedOrder) {
  const std::vector<EpisodeChunk> chunks = CutIntoChunks(2, 23, 10);
  // 23 seeds need 3 chunks of at most 10: 7, 8, 8.
  EXPECT_EQ(Sizes(chunks), (std::vector<size_t>{7, 8, 8, 7, 8, 8}));
  for (size_t k = 0; k < chunks.size(); ++k) {
    EXPECT_EQ(chunks[k].row, static_cast<int64_t>(k / 3));
    const size_t expected_first = k % 3 == 0 ? 0 : chunks[k - 1].first_seed + chunks[k - 1].seeds;
    EXPECT_EQ(chunks[k].first_seed, expected_first) << "chunk " << k;
  }
  EXPECT_EQ(Sizes(CutIntoChunks(1, 100, 10)), std::vector<size_t>(10, 10));
  EXPECT_EQ(Sizes(CutIntoChunks(3, 2, 10)), (std::vector<size_t>{2, 2, 2})) << "short rows stay whole";
  EXPECT_EQ(Sizes(CutIntoChunks(1, 5, 1)), std::vector<size_t>(5, 1));
  EXPECT_TRUE(CutIntoChunks(0, 100, 10).empty());
}

problem::EpisodeOutcome Episode(uint64_t seed, double speed, double collision) {
  problem::EpisodeOutcome outcome;
  outcome.seed = seed;
  outcome.steps = 40;
  outcome.high_speed = speed;
  outcome.right_lane = speed / 2;
  outcome.collision = collision;
  return outcome;
}

TEST(EpisodeChunksTest, JoiningGivesTheWholeRowsEpisodesAndObjectives) {
  const std::vector<EpisodeChunk> chunks = CutIntoChunks(2, 3, 2);  // per row: 1 seed, then 2
  ASSERT_EQ(Sizes(chunks), (std::vector<size_t>{1, 2, 1, 2}));
  const std::vector<problem::EpisodeOutcome> row0 = {Episode(1, 30.5, 0), Episode(2, 12.25, 1), Episode(3, 7, 0)};
  const std::vector<problem::EpisodeOutcome> row1 = {Episode(1, 1, 1), Episode(2, 2, 0), Episode(3, 3, 0)};
  std::vector<RowResult> results(4);
  results[0].episodes = {row0[0]};
  results[0].evaluated_by = "a:1";
  results[1].episodes = {row0[1], row0[2]};
  results[1].evaluated_by = "b:2";
  results[2].episodes = {row1[0]};
  results[2].evaluated_by = "a:1";
  results[3].episodes = {row1[1], row1[2]};
  results[3].evaluated_by = "a:1";
  const Eigen::Vector3d weights(1.0 / 40, 0.5, -1);
  const std::vector<RowResult> joined = JoinChunks(chunks, results, 2, weights);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[0].episodes, row0);
  EXPECT_EQ(joined[1].episodes, row1);
  EXPECT_EQ(joined[0].objectives, problem::ObjectivesFromEpisodes(row0, weights));
  EXPECT_EQ(joined[1].objectives, problem::ObjectivesFromEpisodes(row1, weights));
  EXPECT_EQ(joined[0].evaluated_by, "a:1,b:2");
  EXPECT_EQ(joined[1].evaluated_by, "a:1");
  EXPECT_TRUE(joined[0].error.empty());
}

TEST(EpisodeChunksTest, AChunksErrorIsItsRows) {
  const std::vector<EpisodeChunk> chunks = CutIntoChunks(2, 2, 1);
  std::vector<RowResult> results(4);
  for (RowResult& result : results) result.episodes = {Episode(1, 1, 0)};
  results[3].episodes.clear();
  results[3].error = "decision row 0, seed 2: boom";
  const std::vector<RowResult> joined = JoinChunks(chunks, results, 2, Eigen::Vector3d::Ones());
  EXPECT_TRUE(joined[0].error.empty());
  EXPECT_EQ(joined[1].error, "decision row 0, seed 2: boom");
}

}  // namespace
}  // namespace neuroaction::coordinator
