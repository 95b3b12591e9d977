// The golden-file schema of highway-env scenes (tests/data/GOLDEN_SCHEMA.md):
// the `initial` record, the per-step records, and whole scenario files.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/highway/config.h"
#include "common/highway/env.h"
#include "common/highway/scene.h"
#include "nlohmann/json.hpp"

namespace neuroaction::scenario {

// Reads initial.vehicles (and time, sim_steps, env_rng_state_after_reset when present).
absl::StatusOr<highway::Scene> SceneFromInitialRecord(const nlohmann::json& initial, const highway::EnvConfig& config);

// The `initial` record of the env's current scene, as highway-env's reset leaves it.
nlohmann::json InitialRecord(const highway::Env& env);

// One `steps[t]` record after env.Step(action) returned `result`.
nlohmann::json StepRecord(const highway::Env& env, const highway::StepResult& result, int t);

// Per-vehicle state as in steps[t].vehicles[i] (also substeps[k].vehicles[i]).
nlohmann::json VehicleStepRecord(const highway::Vehicle& vehicle);

// A golden-format scenario file: its config, initial scene and actions.
struct Scenario {
  nlohmann::json document;
  highway::EnvConfig config;
  highway::Scene initial;
  std::vector<int> actions;
};

// The scenario in `text` (a scenario file's contents, already inflated);
// errors begin with `source`, the file's name.
absl::StatusOr<Scenario> ParseScenario(absl::string_view text, const std::string& source);

// ParseScenario of the file at `path` (.gz inflated), read with io::ReadFile's caps.
absl::StatusOr<Scenario> LoadScenario(const std::string& path);

// Plays `actions` from `initial` and returns {"steps": [...]} in the golden schema.
absl::StatusOr<nlohmann::json> Replay(const Scenario& scenario);

}  // namespace neuroaction::scenario
