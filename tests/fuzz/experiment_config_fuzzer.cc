// Fuzz target: an experiment config file as neuroaction-coordinator --config
// and `neuroaction experiment` read it (the bounded JSON pre-check, then
// protobuf's JSON mapping), resolved with every default and range check, and
// a resolved config written back and resolved again, as a resumed run does.
// CheckRunMemory is not called: it reads the machine's memory limit, which
// would make an input's outcome depend on the host.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "coordinator/experiment_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<proto::ExperimentConfig> config = coordinator::ParseExperimentConfig(text, "config.json");
  if (!config.ok()) return 0;
  absl::StatusOr<coordinator::ExperimentSettings> settings = coordinator::ResolveExperimentConfig(*config);
  if (!settings.ok()) return 0;
  absl::StatusOr<proto::ExperimentConfig> resolved = coordinator::ResolvedConfig(*settings);
  if (!resolved.ok()) std::abort();
  absl::StatusOr<coordinator::ExperimentSettings> again = coordinator::ResolveExperimentConfig(*resolved);
  if (!again.ok()) std::abort();  // a resolved config must resolve again
  absl::StatusOr<nlohmann::json> first = coordinator::ResolvedConfigJson(*settings);
  absl::StatusOr<nlohmann::json> second = coordinator::ResolvedConfigJson(*again);
  if (!first.ok() || !second.ok() || *first != *second) std::abort();  // ... to the same settings
  return 0;
}
