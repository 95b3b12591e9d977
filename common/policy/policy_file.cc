#include "common/policy/policy_file.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/io/file.h"
#include "common/policy/layout.h"
#include "common/policy/safetensors.h"

namespace neuroaction::policy {

namespace {

constexpr char kFormatKey[] = "format";
constexpr char kArchitectureKey[] = "architecture";
constexpr char kLayoutKey[] = "layout";
constexpr int64_t kMaxInferredWidth = int64_t{1} << 30;
// 256 M float32 weights; an architecture within the experiment's limits
// (layers of at most 4096) is far below it.
constexpr uint64_t kMaxPolicyFileBytes = uint64_t{1} << 30;

const SafetensorsTensor* FindTensor(const SafetensorsContents& contents, std::string_view name) {
  for (const SafetensorsTensor& tensor : contents.tensors) {
    if (tensor.name == name) return &tensor;
  }
  return nullptr;
}

// SB3's own layout of ActorCriticPolicy puts the actor's tensors under these
// prefixes; anything else in a state_dict belongs to the critic.
bool IsActorTensorName(std::string_view name) {
  return absl::StartsWith(absl::string_view(name.data(), name.size()),
                          "mlp_extractor.policy_net.") ||
         absl::StartsWith(absl::string_view(name.data(), name.size()), "action_net.");
}

absl::StatusOr<PolicyArchitecture> InferArchitecture(const SafetensorsContents& contents) {
  PolicyArchitecture architecture;
  architecture.hidden_sizes.clear();
  const SafetensorsTensor* action = FindTensor(contents, kActionWeightName);
  if (action == nullptr || action->shape.size() != 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors file has no 2-D '", std::string(kActionWeightName),
        "' tensor and no architecture metadata; cannot tell the policy's architecture"));
  }
  for (int i = 0;; ++i) {
    const SafetensorsTensor* weight = FindTensor(contents, HiddenWeightName(i));
    if (weight == nullptr) break;
    if (weight->shape.size() != 2) {
      return absl::InvalidArgumentError(absl::StrCat("tensor '", HiddenWeightName(i),
                                                     "' has shape ", ShapeToString(weight->shape),
                                                     "; expected [out, in]"));
    }
    for (int64_t extent : weight->shape) {
      if (extent > kMaxInferredWidth) {
        return absl::InvalidArgumentError(absl::StrCat("tensor '", HiddenWeightName(i),
                                                       "' has shape ", ShapeToString(weight->shape),
                                                       "; widths above ", kMaxInferredWidth,
                                                       " are not supported"));
      }
    }
    if (i == 0) architecture.observation_size = static_cast<int>(weight->shape[1]);
    architecture.hidden_sizes.push_back(static_cast<int>(weight->shape[0]));
  }
  for (int64_t extent : action->shape) {
    if (extent > kMaxInferredWidth) {
      return absl::InvalidArgumentError(absl::StrCat(
          "tensor '", std::string(kActionWeightName), "' has shape ", ShapeToString(action->shape),
          "; widths above ", kMaxInferredWidth, " are not supported"));
    }
  }
  if (architecture.hidden_sizes.empty()) {
    architecture.observation_size = static_cast<int>(action->shape[1]);
  }
  architecture.action_count = static_cast<int>(action->shape[0]);
  // SB3's default activation_fn for ActorCriticPolicy is nn.Tanh.
  architecture.activation = Activation::kTanh;
  return architecture;
}

}  // namespace

absl::StatusOr<std::string> PolicyToSafetensors(const MlpPolicy& policy) {
  SafetensorsContents contents;
  contents.metadata[kFormatKey] = std::string(kPolicyFormatName);
  contents.metadata[kArchitectureKey] = ArchitectureToJson(policy.architecture());
  contents.metadata[kLayoutKey] = policy.layout().ToJson();

  std::vector<const TensorSlot*> slots;
  for (const TensorSlot& slot : policy.layout().slots()) slots.push_back(&slot);
  std::stable_sort(slots.begin(), slots.end(),
                   [](const TensorSlot* a, const TensorSlot* b) { return a->start < b->start; });
  for (const TensorSlot* slot : slots) {
    absl::StatusOr<std::span<const float>> values = policy.Tensor(slot->name);
    if (!values.ok()) return values.status();
    contents.tensors.push_back({slot->name, "F32", slot->shape, FloatsToLittleEndian(*values)});
  }
  return SerializeSafetensors(contents);
}

absl::StatusOr<MlpPolicy> PolicyFromSafetensors(std::string_view bytes,
                                                const std::optional<PolicyArchitecture>& expected) {
  absl::StatusOr<SafetensorsContents> contents = ParseSafetensors(bytes);
  if (!contents.ok()) return contents.status();

  PolicyArchitecture architecture;
  if (auto it = contents->metadata.find(kArchitectureKey); it != contents->metadata.end()) {
    absl::StatusOr<PolicyArchitecture> stored = ArchitectureFromJson(it->second);
    if (!stored.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("safetensors metadata 'architecture': ", stored.status().message()));
    }
    if (expected.has_value() && *expected != *stored) {
      return absl::InvalidArgumentError(absl::StrCat(
          "policy file holds architecture ", DescribeArchitecture(*stored), "; expected ",
          DescribeArchitecture(*expected)));
    }
    architecture = *stored;
  } else if (expected.has_value()) {
    architecture = *expected;
  } else {
    absl::StatusOr<PolicyArchitecture> inferred = InferArchitecture(*contents);
    if (!inferred.ok()) return inferred.status();
    architecture = *inferred;
  }
  if (absl::Status status = ValidateArchitecture(architecture); !status.ok()) return status;

  // Every tensor is checked against the architecture before anything is
  // allocated: a matching shape proves its data is present in the file, so a
  // header claiming huge layers cannot make us allocate more than the file.
  std::vector<std::pair<std::string, std::vector<float>>> values;
  for (const TensorSpec& spec : ArchitectureTensors(architecture)) {
    const SafetensorsTensor* tensor = FindTensor(*contents, spec.name);
    if (tensor == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat("policy file lacks tensor '", spec.name,
                                                     "' of architecture ",
                                                     DescribeArchitecture(architecture)));
    }
    if (tensor->dtype != "F32") {
      return absl::InvalidArgumentError(absl::StrCat("tensor '", spec.name, "' has dtype ",
                                                     tensor->dtype, "; expected F32"));
    }
    if (tensor->shape != spec.shape) {
      return absl::InvalidArgumentError(absl::StrCat(
          "tensor '", spec.name, "' has shape ", ShapeToString(tensor->shape), "; architecture ",
          DescribeArchitecture(architecture), " expects ", ShapeToString(spec.shape)));
    }
    std::vector<float> tensor_values = FloatsFromLittleEndian(tensor->data);
    for (size_t k = 0; k < tensor_values.size(); ++k) {
      if (!std::isfinite(tensor_values[k])) {
        return absl::InvalidArgumentError(absl::StrCat("tensor '", spec.name, "' value [", k,
                                                       "] is ", tensor_values[k],
                                                       "; expected a finite number"));
      }
    }
    values.emplace_back(spec.name, std::move(tensor_values));
  }

  absl::StatusOr<MlpPolicy> policy = [&]() -> absl::StatusOr<MlpPolicy> {
    auto it = contents->metadata.find(kLayoutKey);
    if (it == contents->metadata.end()) return MlpPolicy::Zeros(architecture);
    absl::StatusOr<ParameterLayout> layout = ParameterLayout::FromJson(it->second);
    if (!layout.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("safetensors metadata 'layout': ", layout.status().message()));
    }
    return MlpPolicy::Zeros(architecture, *std::move(layout));
  }();
  if (!policy.ok()) return policy.status();
  for (const auto& [name, tensor_values] : values) {
    std::span<float> target = *policy->MutableTensor(name);
    std::copy(tensor_values.begin(), tensor_values.end(), target.begin());
  }
  for (const SafetensorsTensor& tensor : contents->tensors) {
    if (IsActorTensorName(tensor.name) && !policy->Tensor(tensor.name).ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "policy file holds actor tensor '", tensor.name, "' that architecture ",
          DescribeArchitecture(architecture), " does not have"));
    }
  }
  return policy;
}

absl::Status WritePolicyFile(const std::string& path, const MlpPolicy& policy) {
  absl::StatusOr<std::string> bytes = PolicyToSafetensors(policy);
  if (!bytes.ok()) return bytes.status();
  return io::WriteFile(path, *bytes);
}

absl::StatusOr<MlpPolicy> ReadPolicyFile(const std::string& path,
                                         const std::optional<PolicyArchitecture>& expected) {
  absl::StatusOr<std::string> read = io::ReadFile(path, io::ReadLimits{.max_file_bytes = kMaxPolicyFileBytes});
  if (!read.ok()) return read.status();
  const std::string& bytes = *read;
  absl::StatusOr<MlpPolicy> policy = PolicyFromSafetensors(bytes, expected);
  if (!policy.ok()) {
    return absl::Status(policy.status().code(),
                        absl::StrCat(path, ": ", policy.status().message()));
  }
  return policy;
}

}  // namespace neuroaction::policy
