// What a run continues from (GenerationLoop::Resume): the algorithm's state
// after its last completed generation and the records of every generation so
// far. Between two generations nothing else is pending: the episode seeds
// of later generations follow from the run seed, and evaluation is a pure
// function of (decision vector, seeds).
#pragma once

#include <vector>

#include "coordinator/generation_record.h"
#include "proto/moea_state.pb.h"

namespace neuroaction::coordinator {

struct Checkpoint {
  // Algorithm::SaveState after generation history.size().
  neuroaction::proto::AlgorithmState algorithm_state;
  std::vector<GenerationRecord> history;
};

}  // namespace neuroaction::coordinator
