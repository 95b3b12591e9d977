#include "common/policy/architecture.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/io/excerpt.h"
#include "common/io/json_reader.h"
#include "nlohmann/json.hpp"

namespace neuroaction::policy {

std::string ActivationName(Activation activation) {
  switch (activation) {
    case Activation::kTanh:
      return "tanh";
    case Activation::kRelu:
      return "relu";
  }
  return "unknown";
}

absl::StatusOr<Activation> ParseActivation(std::string_view name) {
  if (name == "tanh") return Activation::kTanh;
  if (name == "relu") return Activation::kRelu;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown activation '", std::string(name), "'; expected 'tanh' or 'relu'"));
}

absl::Status ValidateArchitecture(const PolicyArchitecture& architecture) {
  if (architecture.observation_size <= 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "observation_size is ", architecture.observation_size, "; expected a positive size"));
  }
  if (architecture.action_count <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("action_count is ", architecture.action_count, "; expected a positive count"));
  }
  for (size_t i = 0; i < architecture.hidden_sizes.size(); ++i) {
    if (architecture.hidden_sizes[i] <= 0) {
      return absl::InvalidArgumentError(absl::StrCat("hidden_sizes[", i, "] is ",
                                                     architecture.hidden_sizes[i],
                                                     "; expected a positive layer width"));
    }
  }
  return absl::OkStatus();
}

int64_t ParameterCount(const PolicyArchitecture& architecture) {
  int64_t count = 0;
  int64_t inputs = architecture.observation_size;
  for (int width : architecture.hidden_sizes) {
    count += inputs * width + width;
    inputs = width;
  }
  count += inputs * architecture.action_count + architecture.action_count;
  return count;
}

std::string DescribeArchitecture(const PolicyArchitecture& architecture) {
  std::string text = absl::StrCat(architecture.observation_size);
  for (int width : architecture.hidden_sizes) {
    absl::StrAppend(&text, " -> ", width, " ", ActivationName(architecture.activation));
  }
  absl::StrAppend(&text, " -> ", architecture.action_count);
  return text;
}

std::string ArchitectureToJson(const PolicyArchitecture& architecture) {
  nlohmann::ordered_json json;
  json["observation_size"] = architecture.observation_size;
  json["hidden_sizes"] = architecture.hidden_sizes;
  json["activation"] = ActivationName(architecture.activation);
  json["action_count"] = architecture.action_count;
  return json.dump();
}

namespace {

absl::StatusOr<int> ReadPositiveInt(const nlohmann::json& object, const char* key) {
  auto it = object.find(key);
  if (it == object.end()) {
    return absl::InvalidArgumentError(absl::StrCat("architecture JSON lacks key '", key, "'"));
  }
  if (!it->is_number_integer() || it->get<int64_t>() <= 0 || it->get<int64_t>() > (1 << 30)) {
    return absl::InvalidArgumentError(absl::StrCat("architecture JSON key '", key, "' is ",
                                                   it->dump(), "; expected a positive integer"));
  }
  return it->get<int>();
}

}  // namespace

absl::StatusOr<PolicyArchitecture> ArchitectureFromJson(std::string_view text) {
  absl::StatusOr<nlohmann::json> document =
      io::ParseJson(absl::string_view(text.data(), text.size()), "architecture");
  if (!document.ok()) return document.status();
  nlohmann::json json = *std::move(document);
  if (!json.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("architecture is not a JSON object: '", io::Excerpt(json.dump()), "'"));
  }
  PolicyArchitecture architecture;
  absl::StatusOr<int> observation_size = ReadPositiveInt(json, "observation_size");
  if (!observation_size.ok()) return observation_size.status();
  absl::StatusOr<int> action_count = ReadPositiveInt(json, "action_count");
  if (!action_count.ok()) return action_count.status();
  architecture.observation_size = *observation_size;
  architecture.action_count = *action_count;

  auto hidden = json.find("hidden_sizes");
  if (hidden == json.end() || !hidden->is_array()) {
    return absl::InvalidArgumentError(
        "architecture JSON key 'hidden_sizes' is missing or not an array of integers");
  }
  architecture.hidden_sizes.clear();
  for (const nlohmann::json& width : *hidden) {
    if (!width.is_number_integer() || width.get<int64_t>() <= 0 ||
        width.get<int64_t>() > (1 << 30)) {
      return absl::InvalidArgumentError(absl::StrCat("architecture JSON hidden_sizes entry ",
                                                     width.dump(),
                                                     " is not a positive integer"));
    }
    architecture.hidden_sizes.push_back(width.get<int>());
  }

  auto activation = json.find("activation");
  if (activation == json.end() || !activation->is_string()) {
    return absl::InvalidArgumentError(
        "architecture JSON key 'activation' is missing or not a string");
  }
  absl::StatusOr<Activation> parsed = ParseActivation(activation->get<std::string>());
  if (!parsed.ok()) return parsed.status();
  architecture.activation = *parsed;
  return architecture;
}

}  // namespace neuroaction::policy
