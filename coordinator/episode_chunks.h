// A row's episode seeds cut into chunks, each sent to the workers as a
// candidate of its own. A front member's test re-evaluation is one row of
// 100 episodes: as one unit, the end of that Evaluate call waits for
// whichever worker thread drew the last long row while the others idle; as
// chunks of a few episodes, every thread stays busy until a short chunk is
// left. The coordinator puts a row's chunks back together in seed order and
// computes its objectives with the function the worker would have used
// (problem::ObjectivesFromEpisodes), so the result is bit for bit that of
// the whole row.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "coordinator/batch_scheduler.h"

namespace neuroaction::coordinator {

struct EpisodeChunk {
  int64_t row = 0;
  size_t first_seed = 0;  // index into the row's seed list
  size_t seeds = 0;       // >= 1
};

// The chunks of `rows` rows of `episodes` seeds each, row by row, in seed
// order: each row cut into the fewest chunks of at most `max_episodes` (>= 1)
// seeds, their sizes differing by at most one.
std::vector<EpisodeChunk> CutIntoChunks(int64_t rows, size_t episodes, size_t max_episodes);

// The rows' results from their chunks' (chunk_results[k] is chunks[k]'s, with
// its episodes): a row's episodes are its chunks' in order and its
// objectives ObjectivesFromEpisodes of them under `weights`; a chunk's error
// is its row's; evaluated_by names each worker that did a chunk of the row
// once, comma-separated, in chunk order.
std::vector<RowResult> JoinChunks(std::span<const EpisodeChunk> chunks, std::vector<RowResult> chunk_results,
                                  int64_t rows, const Eigen::Vector3d& weights);

}  // namespace neuroaction::coordinator
