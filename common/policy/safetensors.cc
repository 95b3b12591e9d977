#include "common/policy/safetensors.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/io/json_reader.h"
#include "common/policy/layout.h"
#include "nlohmann/json.hpp"

namespace neuroaction::policy {

namespace {

constexpr uint64_t kMaxHeaderBytes = 100'000'000;  // the reference reader's limit
constexpr std::string_view kMetadataKey = "__metadata__";

struct DtypeInfo {
  std::string_view name;
  int size;
};
constexpr DtypeInfo kDtypes[] = {
    {"BOOL", 1}, {"U8", 1},  {"I8", 1},  {"F8_E5M2", 1}, {"F8_E4M3", 1},
    {"I16", 2},  {"U16", 2}, {"F16", 2}, {"BF16", 2},    {"I32", 4},
    {"U32", 4},  {"F32", 4}, {"F64", 8}, {"I64", 8},     {"U64", 8},
};

// Non-negative JSON integers below 2^53 (so products of a few stay in range
// after the explicit overflow checks).
bool ReadCount(const nlohmann::json& value, uint64_t* out) {
  if (value.is_number_unsigned()) {
    *out = value.get<uint64_t>();
  } else if (value.is_number_integer() && value.get<int64_t>() >= 0) {
    *out = static_cast<uint64_t>(value.get<int64_t>());
  } else {
    return false;
  }
  return *out < (uint64_t{1} << 53);
}

struct ParsedEntry {
  SafetensorsTensor tensor;
  uint64_t begin = 0;
  uint64_t end = 0;
};

absl::StatusOr<ParsedEntry> ParseEntry(const std::string& name, const nlohmann::json& info) {
  if (!info.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("safetensors tensor '", name, "' has header entry ", info.dump(),
                     "; expected an object with dtype, shape and data_offsets"));
  }
  ParsedEntry entry;
  entry.tensor.name = name;
  auto dtype = info.find("dtype");
  if (dtype == info.end() || !dtype->is_string()) {
    return absl::InvalidArgumentError(
        absl::StrCat("safetensors tensor '", name, "' lacks a string 'dtype'"));
  }
  entry.tensor.dtype = dtype->get<std::string>();
  absl::StatusOr<int> element_size = SafetensorsElementSize(entry.tensor.dtype);
  if (!element_size.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("safetensors tensor '", name, "': ", element_size.status().message()));
  }

  auto shape = info.find("shape");
  if (shape == info.end() || !shape->is_array()) {
    return absl::InvalidArgumentError(
        absl::StrCat("safetensors tensor '", name, "' lacks a 'shape' array"));
  }
  uint64_t elements = 1;
  for (const nlohmann::json& extent_json : *shape) {
    uint64_t extent = 0;
    if (!ReadCount(extent_json, &extent)) {
      return absl::InvalidArgumentError(absl::StrCat("safetensors tensor '", name,
                                                     "' has shape extent ", extent_json.dump(),
                                                     "; expected a non-negative integer"));
    }
    if (extent != 0 && elements > (uint64_t{1} << 53) / extent) {
      return absl::InvalidArgumentError(
          absl::StrCat("safetensors tensor '", name, "' has a shape ", shape->dump(),
                       " whose element count overflows"));
    }
    elements *= extent;
    entry.tensor.shape.push_back(static_cast<int64_t>(extent));
  }

  auto offsets = info.find("data_offsets");
  if (offsets == info.end() || !offsets->is_array() || offsets->size() != 2 ||
      !ReadCount((*offsets)[0], &entry.begin) || !ReadCount((*offsets)[1], &entry.end)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors tensor '", name, "' has data_offsets ",
        offsets == info.end() ? std::string("(missing)") : offsets->dump(),
        "; expected [begin, end] with non-negative integers"));
  }
  if (entry.end < entry.begin) {
    return absl::InvalidArgumentError(absl::StrCat("safetensors tensor '", name,
                                                   "' has data_offsets [", entry.begin, ", ",
                                                   entry.end, "] with end before begin"));
  }
  const uint64_t expected_bytes = elements * static_cast<uint64_t>(*element_size);
  if (entry.end - entry.begin != expected_bytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors tensor '", name, "' spans ", entry.end - entry.begin, " bytes; dtype ",
        entry.tensor.dtype, " with shape ", ShapeToString(entry.tensor.shape), " needs ",
        expected_bytes));
  }
  return entry;
}

}  // namespace

absl::StatusOr<int> SafetensorsElementSize(std::string_view dtype) {
  for (const DtypeInfo& info : kDtypes) {
    if (info.name == dtype) return info.size;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown safetensors dtype '", std::string(dtype), "'"));
}

absl::StatusOr<std::string> SerializeSafetensors(const SafetensorsContents& contents) {
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!contents.metadata.empty()) {
    nlohmann::ordered_json metadata = nlohmann::ordered_json::object();
    for (const auto& [key, value] : contents.metadata) metadata[key] = value;
    header[std::string(kMetadataKey)] = std::move(metadata);
  }
  std::set<std::string> names;
  uint64_t offset = 0;
  for (const SafetensorsTensor& tensor : contents.tensors) {
    if (tensor.name.empty() || tensor.name == kMetadataKey) {
      return absl::InvalidArgumentError(
          absl::StrCat("cannot store a tensor named '", tensor.name, "' in safetensors"));
    }
    if (!names.insert(tensor.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("tensor '", tensor.name, "' appears twice"));
    }
    absl::StatusOr<int> element_size = SafetensorsElementSize(tensor.dtype);
    if (!element_size.ok()) return element_size.status();
    int64_t elements = 1;
    for (int64_t extent : tensor.shape) {
      if (extent < 0) {
        return absl::InvalidArgumentError(absl::StrCat("tensor '", tensor.name,
                                                       "' has negative shape ",
                                                       ShapeToString(tensor.shape)));
      }
      elements *= extent;
    }
    if (static_cast<uint64_t>(elements) * static_cast<uint64_t>(*element_size) !=
        tensor.data.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "tensor '", tensor.name, "' has ", tensor.data.size(), " bytes; ", tensor.dtype,
          " with shape ", ShapeToString(tensor.shape), " needs ", elements * *element_size));
    }
    nlohmann::ordered_json info;
    info["dtype"] = tensor.dtype;
    info["shape"] = tensor.shape;
    info["data_offsets"] = {offset, offset + tensor.data.size()};
    header[tensor.name] = std::move(info);
    offset += tensor.data.size();
  }
  std::string header_text = header.dump();
  header_text.append((8 - header_text.size() % 8) % 8, ' ');

  std::string bytes;
  bytes.reserve(8 + header_text.size() + offset);
  const uint64_t header_length = header_text.size();
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((header_length >> (8 * i)) & 0xFF));
  bytes += header_text;
  for (const SafetensorsTensor& tensor : contents.tensors) bytes += tensor.data;
  return bytes;
}

absl::StatusOr<SafetensorsContents> ParseSafetensors(std::string_view bytes) {
  if (bytes.size() < 8) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors data is ", bytes.size(),
        " bytes; expected at least 8 (the little-endian header length)"));
  }
  uint64_t header_length = 0;
  for (int i = 0; i < 8; ++i) {
    header_length |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  }
  const uint64_t available = bytes.size() - 8;
  if (header_length > available) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors header length is ", header_length, " bytes but only ", available,
        " bytes follow the length field (truncated or not a safetensors file)"));
  }
  if (header_length > kMaxHeaderBytes) {
    return absl::InvalidArgumentError(absl::StrCat("safetensors header length is ",
                                                   header_length, " bytes; at most ",
                                                   kMaxHeaderBytes, " are accepted"));
  }
  const std::string_view header_text = bytes.substr(8, header_length);
  if (header_text.empty() || header_text.front() != '{') {
    return absl::InvalidArgumentError("safetensors header does not begin with '{'");
  }
  absl::StatusOr<nlohmann::json> parsed =
      io::ParseJson(absl::string_view(header_text.data(), header_text.size()), "safetensors header");
  if (!parsed.ok()) return parsed.status();
  const nlohmann::json& header = *parsed;
  if (!header.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("safetensors header (", header_length, " bytes) is not a JSON object"));
  }

  SafetensorsContents contents;
  std::vector<ParsedEntry> entries;
  for (const auto& [key, value] : header.items()) {
    if (key == kMetadataKey) {
      if (!value.is_object()) {
        return absl::InvalidArgumentError("safetensors __metadata__ is not a JSON object");
      }
      for (const auto& [meta_key, meta_value] : value.items()) {
        if (!meta_value.is_string()) {
          return absl::InvalidArgumentError(
              absl::StrCat("safetensors __metadata__ value of '", meta_key, "' is ",
                           meta_value.dump(), "; expected a string"));
        }
        contents.metadata[meta_key] = meta_value.get<std::string>();
      }
      continue;
    }
    absl::StatusOr<ParsedEntry> entry = ParseEntry(key, value);
    if (!entry.ok()) return entry.status();
    entries.push_back(*std::move(entry));
  }

  std::stable_sort(entries.begin(), entries.end(), [](const ParsedEntry& a, const ParsedEntry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  const uint64_t buffer_size = available - header_length;
  const std::string_view buffer = bytes.substr(8 + header_length);
  uint64_t covered = 0;
  for (ParsedEntry& entry : entries) {
    if (entry.begin != covered) {
      return absl::InvalidArgumentError(absl::StrCat(
          "safetensors tensor '", entry.tensor.name, "' begins at byte ", entry.begin,
          " of the data buffer; expected ", covered,
          " (tensors must be contiguous without gaps or overlaps)"));
    }
    if (entry.end > buffer_size) {
      return absl::InvalidArgumentError(absl::StrCat(
          "safetensors tensor '", entry.tensor.name, "' ends at byte ", entry.end,
          " but the data buffer has only ", buffer_size, " bytes (truncated file?)"));
    }
    entry.tensor.data = std::string(buffer.substr(entry.begin, entry.end - entry.begin));
    covered = entry.end;
    contents.tensors.push_back(std::move(entry.tensor));
  }
  if (covered != buffer_size) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safetensors tensors cover ", covered, " bytes of a ", buffer_size,
        "-byte data buffer; the format requires them to cover it exactly"));
  }
  return contents;
}

std::string FloatsToLittleEndian(std::span<const float> values) {
  std::string bytes;
  bytes.reserve(values.size() * 4);
  for (float value : values) {
    const uint32_t bits = std::bit_cast<uint32_t>(value);
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
  }
  return bytes;
}

std::vector<float> FloatsFromLittleEndian(std::string_view bytes) {
  std::vector<float> values(bytes.size() / 4);
  for (size_t k = 0; k < values.size(); ++k) {
    uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) {
      bits |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[4 * k + i])) << (8 * i);
    }
    values[k] = std::bit_cast<float>(bits);
  }
  return values;
}

}  // namespace neuroaction::policy
