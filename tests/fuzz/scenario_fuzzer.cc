// Fuzz target: a plain (.json) scenario file as `neuroaction highway replay`
// and the golden tests read it: the bounded JSON reader, the config, the
// initial scene and the actions. The replay itself is not run: its cost
// grows with the config's frequencies and vehicle count, so the fuzzer would
// spend its time in the simulator rather than in the loader.
#include <cstddef>
#include <cstdint>

#include "absl/strings/string_view.h"
#include "common/scenario/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  (void)neuroaction::scenario::ParseScenario(text, "scenario.json");
  return 0;
}
