// The output directory of a run, a contract for downstream scripts:
//   summary.json      {"algorithm", "seed", "evaluations", "training_episodes",
//                      "generations", "population", "objective_names",
//                      "reference_point", "hv_train", "hv_test", "front_train",
//                      "front_test", "wall_seconds", "config"} and, for a
//                      baseline run, "baseline" (its own settings)
//   generations.csv   generation,evaluations,hv,front_size,seconds,episode_seeds
//   front.csv         id,train_speed,train_right_lane,train_collision,
//                     test_speed,test_right_lane,test_collision
//   policies/<id>.safetensors  every front member (SB3-loadable)
//   layout.json       the decision-vector layout table
// front_train[i], front_test[i] and front.csv row i describe policy i.
// Numbers are written in shortest round-trip form.
#pragma once

#include <string>

#include "absl/status/status.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_run.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator {

// The summary.json document; `baseline`, unless null, is written last under
// "baseline".
absl::StatusOr<nlohmann::ordered_json> SummaryJson(const ExperimentSettings& settings, const ExperimentResult& result,
                                                   const nlohmann::ordered_json& baseline = nullptr);

// Creates `directory` if needed and writes every file above, each through
// io::WriteFile (synced, renamed into place): summary.json is removed first
// and written last, so it stands only beside a complete set of this run's
// files; an error (a full disk, say) leaves no summary.json.
absl::Status WriteExperimentOutput(const ExperimentSettings& settings, const ExperimentResult& result,
                                   const std::string& directory,
                                   const nlohmann::ordered_json& baseline = nullptr);

}  // namespace neuroaction::coordinator
