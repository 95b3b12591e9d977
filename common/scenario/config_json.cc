#include "common/scenario/config_json.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/scenario/env_config_fields.h"
#include "common/scenario/json_fields.h"

namespace neuroaction::scenario {

absl::StatusOr<highway::EnvConfig> ParseEnvConfig(const nlohmann::json& dict, const highway::EnvConfig& base) {
  highway::EnvConfig config = base;
  if (absl::Status s = ParseEnvConfigSection(Field{dict, "config"}, "", config); !s.ok()) return s;
  // Rules between keys (policy_frequency divides simulation_frequency,
  // initial_lane_id below lanes_count, ...) and the simulator's own bounds.
  if (const random::Result<void> valid = highway::ValidateConfig(config); !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("config: ", valid.error()));
  }
  return config;
}

nlohmann::json EnvConfigToJson(const highway::EnvConfig& config) { return WriteEnvConfigSection(config, ""); }

}  // namespace neuroaction::scenario
