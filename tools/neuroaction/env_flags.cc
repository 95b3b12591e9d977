#include "tools/neuroaction/env_flags.h"

#include <optional>
#include <string>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/io/excerpt.h"
#include "common/io/json_reader.h"
#include "common/scenario/config_json.h"
#include "nlohmann/json.hpp"
#include "tools/neuroaction/flags.h"

namespace neuroaction::cli {

absl::StatusOr<highway::EnvConfig> EnvConfigFromFlags() {
  const std::string preset = absl::GetFlag(FLAGS_preset);
  const random::Result<highway::EnvConfig> base = highway::PresetConfig(preset);
  if (!base.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--preset=", io::Excerpt(preset), ": unknown preset, expected highway-v0 or highway-fast-v0"));
  }
  const std::string path = absl::GetFlag(FLAGS_config);
  if (path.empty()) return base.value();
  absl::StatusOr<nlohmann::json> dict = io::ReadJsonFile(path);
  if (!dict.ok()) return dict.status();
  absl::StatusOr<highway::EnvConfig> config = scenario::ParseEnvConfig(*dict, base.value());
  if (!config.ok()) return absl::InvalidArgumentError(absl::StrCat(path, ": ", config.status().message()));
  return config;
}

}  // namespace neuroaction::cli
