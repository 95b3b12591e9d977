// Fuzz target: a safetensors file as `neuroaction highway drive --policy` and
// the policy readers take it: the container parser, then the policy decoder
// (architecture from the metadata or inferred from the shapes). A container
// that parses must serialize and parse back to the same tensors.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/policy/policy_file.h"
#include "common/policy/safetensors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction::policy;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<SafetensorsContents> contents = ParseSafetensors(bytes);
  // PolicyFromSafetensors begins with this same parse and returns its error,
  // so running it on a container that does not parse would only repeat the
  // work (most inputs are such containers).
  if (!contents.ok()) return 0;
  absl::StatusOr<std::string> written = SerializeSafetensors(*contents);
  if (!written.ok()) std::abort();
  absl::StatusOr<SafetensorsContents> reread = ParseSafetensors(*written);
  if (!reread.ok() || reread->tensors.size() != contents->tensors.size() ||
      reread->metadata != contents->metadata) {
    std::abort();
  }
  for (size_t i = 0; i < contents->tensors.size(); ++i) {
    const SafetensorsTensor& a = contents->tensors[i];
    const SafetensorsTensor& b = reread->tensors[i];
    if (a.name != b.name || a.dtype != b.dtype || a.shape != b.shape || a.data != b.data) std::abort();
  }
  (void)PolicyFromSafetensors(bytes);
  return 0;
}
