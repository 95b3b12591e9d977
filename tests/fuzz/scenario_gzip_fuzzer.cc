// Fuzz target: a gzip (.json.gz) scenario file as LoadScenario reads one:
// inflated with the file reader's decompressed-size cap, then the scenario
// loader. The cap is lowered to 1 MiB here so that a small gzip bomb, which
// the real cap (64 MiB) stops the same way, costs the fuzzer milliseconds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/strings/string_view.h"
#include "common/io/file.h"
#include "common/scenario/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  const absl::string_view compressed(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<std::string> text = io::InflateGzip(compressed, "scenario.json.gz", uint64_t{1} << 20);
  if (!text.ok()) return 0;
  (void)scenario::ParseScenario(*text, "scenario.json.gz");
  return 0;
}
