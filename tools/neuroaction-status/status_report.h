// How neuroaction-status prints a coordinator's RunStatus: a table for
// people, or one JSON object for scripts. The JSON is a contract (README.md,
// "Status JSON"): exactly the fields
//   run_id, state, algorithm, generation, generations, evaluations,
//   evaluations_budget, hypervolume, front_size, eta_seconds,
//   checkpoint_generation,
//   workers[{address, state, threads, in_flight, completed, failed,
//            evaluations_per_s}]
// in that order.
#pragma once

#include <string>

#include "nlohmann/json.hpp"
#include "proto/v1/coordinator.pb.h"

namespace neuroaction::status {

nlohmann::ordered_json StatusJson(const v1::RunStatus& status);

// A few lines on the run, then one row per worker; ends with a newline.
std::string StatusTable(const v1::RunStatus& status);

}  // namespace neuroaction::status
