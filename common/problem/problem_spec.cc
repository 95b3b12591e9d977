#include "common/problem/problem_spec.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/highway/env.h"
#include "common/policy/architecture.h"
#include "common/scenario/config_json.h"
#include "nlohmann/json.hpp"

namespace neuroaction::problem {

absl::StatusOr<policy::PolicyArchitecture> ArchitectureFor(const highway::EnvConfig& env,
                                                           std::vector<int> hidden_sizes,
                                                           policy::Activation activation) {
  // The simulator is the authority on its observation shape and action set.
  const random::Result<highway::Env> created = highway::Env::Create(env);
  if (!created.ok()) return absl::InvalidArgumentError(absl::StrCat("env config: ", created.error()));
  const highway::Env& probe = created.value();
  policy::PolicyArchitecture architecture;
  architecture.observation_size = probe.observation_rows() * probe.observation_columns();
  architecture.hidden_sizes = std::move(hidden_sizes);
  architecture.activation = activation;
  architecture.action_count = probe.num_actions();
  if (absl::Status status = policy::ValidateArchitecture(architecture); !status.ok()) return status;
  return architecture;
}

absl::Status ValidateProblemSpec(const ProblemSpec& spec) {
  absl::StatusOr<policy::PolicyArchitecture> expected =
      ArchitectureFor(spec.env, spec.architecture.hidden_sizes, spec.architecture.activation);
  if (!expected.ok()) return expected.status();
  if (absl::Status status = policy::ValidateArchitecture(spec.architecture); !status.ok()) return status;
  if (spec.architecture.observation_size != expected->observation_size ||
      spec.architecture.action_count != expected->action_count) {
    return absl::InvalidArgumentError(absl::StrCat(
        "policy architecture ", policy::DescribeArchitecture(spec.architecture), " does not fit the env: expected ",
        expected->observation_size, " inputs (vehicles x features) and ", expected->action_count, " actions"));
  }
  return absl::OkStatus();
}

std::string ProblemSpecToJson(const ProblemSpec& spec) {
  const nlohmann::json document = {
      {"env_config", scenario::EnvConfigToJson(spec.env)},
      {"architecture", nlohmann::json::parse(policy::ArchitectureToJson(spec.architecture))},
      {"objective_scaling", ObjectiveScalingName(spec.scaling)},
      {"stochastic_actions", spec.stochastic_actions},
  };
  return document.dump();
}

absl::StatusOr<ProblemSpec> ProblemSpecFromJson(std::string_view json) {
  const nlohmann::json document = nlohmann::json::parse(json, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded() || !document.is_object()) {
    return absl::InvalidArgumentError("problem spec: not a JSON object");
  }
  for (const char* key : {"env_config", "architecture", "objective_scaling", "stochastic_actions"}) {
    if (!document.contains(key)) return absl::InvalidArgumentError(absl::StrCat("problem spec: missing '", key, "'"));
  }
  if (document.size() != 4) return absl::InvalidArgumentError("problem spec: unexpected keys besides the four known ones");
  ProblemSpec spec;
  absl::StatusOr<highway::EnvConfig> env = scenario::ParseEnvConfig(document["env_config"]);
  if (!env.ok()) return env.status();
  spec.env = *std::move(env);
  absl::StatusOr<policy::PolicyArchitecture> architecture =
      policy::ArchitectureFromJson(document["architecture"].dump());
  if (!architecture.ok()) return architecture.status();
  spec.architecture = *std::move(architecture);
  if (!document["objective_scaling"].is_string()) {
    return absl::InvalidArgumentError("problem spec: 'objective_scaling' must be a string");
  }
  absl::StatusOr<ObjectiveScaling> scaling = ParseObjectiveScaling(document["objective_scaling"].get<std::string>());
  if (!scaling.ok()) return scaling.status();
  spec.scaling = *scaling;
  if (!document["stochastic_actions"].is_boolean()) {
    return absl::InvalidArgumentError("problem spec: 'stochastic_actions' must be true or false");
  }
  spec.stochastic_actions = document["stochastic_actions"].get<bool>();
  if (absl::Status status = ValidateProblemSpec(spec); !status.ok()) return status;
  return spec;
}

}  // namespace neuroaction::problem
