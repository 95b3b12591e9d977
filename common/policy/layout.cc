#include "common/policy/layout.h"

#include <algorithm>
#include <limits>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/io/json_reader.h"
#include "nlohmann/json.hpp"

namespace neuroaction::policy {

std::string HiddenWeightName(int hidden_layer) {
  return absl::StrCat("mlp_extractor.policy_net.", 2 * hidden_layer, ".weight");
}

std::string HiddenBiasName(int hidden_layer) {
  return absl::StrCat("mlp_extractor.policy_net.", 2 * hidden_layer, ".bias");
}

std::string ShapeToString(const std::vector<int64_t>& shape) {
  return absl::StrCat("[", absl::StrJoin(shape, ","), "]");
}

std::vector<TensorSpec> ArchitectureTensors(const PolicyArchitecture& architecture) {
  std::vector<TensorSpec> tensors;
  int64_t inputs = architecture.observation_size;
  for (size_t i = 0; i < architecture.hidden_sizes.size(); ++i) {
    const int64_t width = architecture.hidden_sizes[i];
    tensors.push_back({HiddenWeightName(static_cast<int>(i)), {width, inputs}});
    tensors.push_back({HiddenBiasName(static_cast<int>(i)), {width}});
    inputs = width;
  }
  tensors.push_back({std::string(kActionWeightName), {architecture.action_count, inputs}});
  tensors.push_back({std::string(kActionBiasName), {architecture.action_count}});
  return tensors;
}

absl::StatusOr<ParameterLayout> ParameterLayout::ForArchitecture(
    const PolicyArchitecture& architecture) {
  if (absl::Status status = ValidateArchitecture(architecture); !status.ok()) return status;
  std::vector<TensorSlot> slots;
  int64_t offset = 0;
  for (TensorSpec& spec : ArchitectureTensors(architecture)) {
    int64_t size = 1;
    for (int64_t extent : spec.shape) size *= extent;
    slots.push_back({std::move(spec.name), offset, offset + size, std::move(spec.shape)});
    offset += size;
  }
  return ParameterLayout(std::move(slots), offset);
}

absl::StatusOr<ParameterLayout> ParameterLayout::FromSlots(std::vector<TensorSlot> slots) {
  std::set<std::string> names;
  for (const TensorSlot& slot : slots) {
    if (slot.name.empty()) return absl::InvalidArgumentError("layout has a tensor with an empty name");
    if (!names.insert(slot.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("layout names tensor '", slot.name, "' more than once"));
    }
    int64_t elements = 1;
    for (int64_t extent : slot.shape) {
      if (extent < 0 || (extent > 0 && elements > std::numeric_limits<int32_t>::max() / extent)) {
        return absl::InvalidArgumentError(absl::StrCat("layout tensor '", slot.name,
                                                       "' has invalid shape ",
                                                       ShapeToString(slot.shape)));
      }
      elements *= extent;
    }
    if (slot.start < 0 || slot.end < slot.start || slot.end - slot.start != elements) {
      return absl::InvalidArgumentError(absl::StrCat(
          "layout tensor '", slot.name, "' spans [", slot.start, ", ", slot.end, "), ",
          slot.end - slot.start, " values; its shape ", ShapeToString(slot.shape), " holds ",
          elements));
    }
  }
  std::vector<const TensorSlot*> by_start;
  for (const TensorSlot& slot : slots) by_start.push_back(&slot);
  std::stable_sort(by_start.begin(), by_start.end(),
                   [](const TensorSlot* a, const TensorSlot* b) { return a->start < b->start; });
  int64_t covered = 0;
  for (const TensorSlot* slot : by_start) {
    if (slot->start != covered) {
      return absl::InvalidArgumentError(absl::StrCat(
          "layout tensor '", slot->name, "' starts at ", slot->start, "; expected ", covered,
          " so that the tensors tile the decision vector without gaps or overlaps"));
    }
    covered = slot->end;
  }
  return ParameterLayout(std::move(slots), covered);
}

const TensorSlot* ParameterLayout::Find(std::string_view name) const {
  for (const TensorSlot& slot : slots_) {
    if (slot.name == name) return &slot;
  }
  return nullptr;
}

absl::Status ParameterLayout::CheckDescribes(const PolicyArchitecture& architecture) const {
  if (absl::Status status = ValidateArchitecture(architecture); !status.ok()) return status;
  const std::vector<TensorSpec> expected = ArchitectureTensors(architecture);
  if (expected.size() != slots_.size()) {
    return absl::InvalidArgumentError(absl::StrCat("layout has ", slots_.size(),
                                                   " tensors; architecture ",
                                                   DescribeArchitecture(architecture), " has ",
                                                   expected.size()));
  }
  for (const TensorSpec& spec : expected) {
    const TensorSlot* slot = Find(spec.name);
    if (slot == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("layout lacks tensor '", spec.name, "' of architecture ",
                       DescribeArchitecture(architecture)));
    }
    if (slot->shape != spec.shape) {
      return absl::InvalidArgumentError(absl::StrCat(
          "layout tensor '", spec.name, "' has shape ", ShapeToString(slot->shape),
          "; architecture ", DescribeArchitecture(architecture), " expects ",
          ShapeToString(spec.shape)));
    }
  }
  return absl::OkStatus();
}

std::string ParameterLayout::ToJson() const {
  nlohmann::ordered_json tensors = nlohmann::ordered_json::array();
  for (const TensorSlot& slot : slots_) {
    nlohmann::ordered_json entry;
    entry["name"] = slot.name;
    entry["start"] = slot.start;
    entry["end"] = slot.end;
    entry["shape"] = slot.shape;
    tensors.push_back(std::move(entry));
  }
  nlohmann::ordered_json json;
  json["dimension"] = dimension_;
  json["tensors"] = std::move(tensors);
  return json.dump();
}

absl::StatusOr<ParameterLayout> ParameterLayout::FromJson(std::string_view text) {
  absl::StatusOr<nlohmann::json> parsed = io::ParseJson(absl::string_view(text.data(), text.size()), "layout");
  if (!parsed.ok()) return parsed.status();
  const nlohmann::json json = *std::move(parsed);
  if (!json.is_object()) return absl::InvalidArgumentError("layout is not a JSON object");
  auto tensors = json.find("tensors");
  if (tensors == json.end() || !tensors->is_array()) {
    return absl::InvalidArgumentError("layout JSON lacks a 'tensors' array");
  }
  std::vector<TensorSlot> slots;
  for (const nlohmann::json& entry : *tensors) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() ||
        !entry.contains("start") || !entry["start"].is_number_integer() ||
        !entry.contains("end") || !entry["end"].is_number_integer() ||
        !entry.contains("shape") || !entry["shape"].is_array()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "layout entry ", entry.dump(),
          " is not {\"name\": string, \"start\": int, \"end\": int, \"shape\": [int, ...]}"));
    }
    TensorSlot slot;
    slot.name = entry["name"].get<std::string>();
    slot.start = entry["start"].get<int64_t>();
    slot.end = entry["end"].get<int64_t>();
    for (const nlohmann::json& extent : entry["shape"]) {
      if (!extent.is_number_integer()) {
        return absl::InvalidArgumentError(
            absl::StrCat("layout tensor '", slot.name, "' has a non-integer extent ", extent.dump()));
      }
      slot.shape.push_back(extent.get<int64_t>());
    }
    slots.push_back(std::move(slot));
  }
  absl::StatusOr<ParameterLayout> layout = FromSlots(std::move(slots));
  if (!layout.ok()) return layout.status();
  auto dimension = json.find("dimension");
  if (dimension != json.end() &&
      (!dimension->is_number_integer() || dimension->get<int64_t>() != layout->dimension())) {
    return absl::InvalidArgumentError(absl::StrCat("layout JSON states dimension ",
                                                   dimension->dump(), " but its tensors cover ",
                                                   layout->dimension(), " values"));
  }
  return layout;
}

}  // namespace neuroaction::policy
