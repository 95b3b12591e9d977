// The highway-env config keys we read and write, as one table: each key with
// its JSON type, the values accepted, its meaning, and the functions that
// parse it into an EnvConfig and write it back. ParseEnvConfig,
// EnvConfigToJson and the table in docs/inputs.md all come from it (EnvPool
// keeps one DefaultConfig() the same way), so a key cannot be read without
// being written or documented.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/highway/config.h"
#include "common/scenario/json_fields.h"
#include "nlohmann/json.hpp"

namespace neuroaction::scenario {

struct EnvConfigField {
  // As in the dict; keys of the "observation" and "action" sub-dicts carry
  // their prefix ("observation.vehicles_count").
  std::string key;
  std::string type;      // "integer", "number", "boolean", "string", "object", ...
  std::string accepted;  // the values taken, e.g. "[1, 1000]", "\"Kinematics\""
  std::string meaning;
  // Reads `field` (whose path names it in errors) into the config.
  std::function<absl::Status(const Field& field, highway::EnvConfig& config)> parse;
  // Its value in the full config dict; empty for keys that are accepted and
  // ignored (rendering) and so never written.
  std::function<nlohmann::json(const highway::EnvConfig& config)> write;
};

// Every key, top-level keys first in the order of highway-env's
// default_config(), each sub-dict's keys after its own entry.
const std::vector<EnvConfigField>& EnvConfigFields();

// Reads the keys of `dict` (an object) into `config`: the top level for an
// empty prefix, else the sub-dict whose table keys start with `prefix`
// ("observation."). An unknown key is an error naming its path.
absl::Status ParseEnvConfigSection(const Field& dict, const std::string& prefix, highway::EnvConfig& config);

// The same keys' values as a dict (sub-dicts nested).
nlohmann::json WriteEnvConfigSection(const highway::EnvConfig& config, const std::string& prefix);

// The table of docs/inputs.md ("key | type | accepted | default | meaning"),
// defaults being those of highway-v0.
std::string EnvConfigFieldsMarkdown();

}  // namespace neuroaction::scenario
