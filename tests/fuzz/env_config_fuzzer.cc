// Fuzz target: an env config file as `neuroaction highway ... --config FILE`
// reads it (the bounded JSON reader, then the env config keys on top of
// highway-v0), then what the user does next: an Env from it and a reset.
// A config that parses must also survive its own round trip: the dict it is
// written as (summary.json's env_config) reads back to the same dict.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "absl/strings/string_view.h"
#include "common/highway/config.h"
#include "common/highway/env.h"
#include "common/io/json_reader.h"
#include "common/scenario/config_json.h"

namespace {

// Resets cost about (vehicles x lanes) spawn attempts; beyond these the
// fuzzer would spend its time in the simulator, not in the parser.
constexpr int kMaxResetVehicles = 20;
constexpr int kMaxResetLanes = 10;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<nlohmann::json> dict = io::ParseJson(text, "config.json");
  if (!dict.ok()) return 0;
  const highway::EnvConfig base = highway::PresetConfig("highway-v0").value();
  absl::StatusOr<highway::EnvConfig> config = scenario::ParseEnvConfig(*dict, base);
  if (!config.ok()) return 0;

  const nlohmann::json written = scenario::EnvConfigToJson(*config);
  absl::StatusOr<highway::EnvConfig> reread = scenario::ParseEnvConfig(written);
  if (!reread.ok() || scenario::EnvConfigToJson(*reread) != written) std::abort();

  random::Result<highway::Env> env = highway::Env::Create(*config);
  if (!env.ok()) std::abort();  // ParseEnvConfig validated it
  if (config->vehicles_count <= kMaxResetVehicles && config->lanes_count <= kMaxResetLanes) {
    env.value().Reset(0);
  }
  return 0;
}
