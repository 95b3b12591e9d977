#include "coordinator/episode_chunks.h"

#include <algorithm>
#include <string>
#include <utility>

#include "absl/strings/str_split.h"
#include "common/problem/objectives.h"

namespace neuroaction::coordinator {

std::vector<EpisodeChunk> CutIntoChunks(int64_t rows, size_t episodes, size_t max_episodes) {
  max_episodes = std::max<size_t>(1, max_episodes);
  const size_t per_row = episodes == 0 ? 0 : (episodes + max_episodes - 1) / max_episodes;
  std::vector<EpisodeChunk> chunks;
  chunks.reserve(static_cast<size_t>(std::max<int64_t>(0, rows)) * per_row);
  for (int64_t row = 0; row < rows; ++row) {
    for (size_t c = 0; c < per_row; ++c) {
      const size_t begin = c * episodes / per_row;
      const size_t end = (c + 1) * episodes / per_row;
      chunks.push_back(EpisodeChunk{.row = row, .first_seed = begin, .seeds = end - begin});
    }
  }
  return chunks;
}

std::vector<RowResult> JoinChunks(std::span<const EpisodeChunk> chunks, std::vector<RowResult> chunk_results,
                                  int64_t rows, const Eigen::Vector3d& weights) {
  std::vector<RowResult> joined(static_cast<size_t>(std::max<int64_t>(0, rows)));
  for (size_t k = 0; k < chunks.size() && k < chunk_results.size(); ++k) {
    RowResult& row = joined[static_cast<size_t>(chunks[k].row)];
    RowResult& chunk = chunk_results[k];
    if (row.error.empty() && !chunk.error.empty()) row.error = chunk.error;
    row.episodes.insert(row.episodes.end(), chunk.episodes.begin(), chunk.episodes.end());
    const std::vector<std::string> named = absl::StrSplit(row.evaluated_by, ',', absl::SkipEmpty());
    if (std::find(named.begin(), named.end(), chunk.evaluated_by) == named.end()) {
      row.evaluated_by += (row.evaluated_by.empty() ? "" : ",") + chunk.evaluated_by;
    }
  }
  for (RowResult& row : joined) {
    if (row.error.empty()) row.objectives = problem::ObjectivesFromEpisodes(row.episodes, weights);
  }
  return joined;
}

}  // namespace neuroaction::coordinator
