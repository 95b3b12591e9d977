// One line of a run's history: what a generation of the MOEA loop did.
// generations.csv and the run store's generations table hold these.
#pragma once

#include <cstdint>
#include <vector>

namespace neuroaction::coordinator {

struct GenerationRecord {
  int64_t generation = 0;   // 1 = the initial population
  int64_t evaluations = 0;  // cumulative, after this generation
  double hypervolume = 0;   // of the population's front (training objectives)
  int front_size = 0;       // distinct non-dominated policies
  double seconds = 0;       // wall-clock seconds of the run so far (a timing)
  std::vector<uint64_t> episode_seeds;  // this generation's training seeds

  friend bool operator==(const GenerationRecord&, const GenerationRecord&) = default;
};

}  // namespace neuroaction::coordinator
