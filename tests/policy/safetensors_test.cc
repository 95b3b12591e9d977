#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "common/policy/encoding.h"
#include "common/policy/initialization.h"
#include "common/policy/policy_file.h"
#include "common/policy/safetensors.h"
#include "gtest/gtest.h"

namespace neuroaction::policy {
namespace {

// Bytes assembled by hand, independently of the code under test.
std::string LittleEndian64(uint64_t value) {
  std::string bytes;
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
  return bytes;
}

std::string FloatBits(std::initializer_list<uint32_t> bit_patterns) {
  std::string bytes;
  for (uint32_t bits : bit_patterns) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
  }
  return bytes;
}

std::string HandBuiltFile(const std::string& header, const std::string& data) {
  return LittleEndian64(header.size()) + header + data;
}

PolicyArchitecture TinyArchitecture() {
  PolicyArchitecture architecture;
  architecture.observation_size = 3;
  architecture.hidden_sizes = {2};
  architecture.activation = Activation::kTanh;
  architecture.action_count = 2;
  return architecture;
}

TEST(PolicyFileTest, ExportIsByteExactForATinyPolicy) {
  // Values k/4 - 1.5 for k = 0..13, all exact in float32.
  Eigen::VectorXd x(14);
  for (int k = 0; k < 14; ++k) x[k] = 0.25 * k - 1.5;
  absl::StatusOr<MlpPolicy> policy =
      DecodePolicy(TinyArchitecture(), std::span<const double>(x.data(), 14));
  ASSERT_TRUE(policy.ok()) << policy.status();

  std::string header =
      R"json({"__metadata__":{"architecture":"{\"observation_size\":3,\"hidden_sizes\":[2],\"activation\":\"tanh\",\"action_count\":2}",)json"
      R"json("format":"neuroaction.mlp_policy",)json"
      R"json("layout":"{\"dimension\":14,\"tensors\":[{\"name\":\"mlp_extractor.policy_net.0.weight\",\"start\":0,\"end\":6,\"shape\":[2,3]},)json"
      R"json({\"name\":\"mlp_extractor.policy_net.0.bias\",\"start\":6,\"end\":8,\"shape\":[2]},)json"
      R"json({\"name\":\"action_net.weight\",\"start\":8,\"end\":12,\"shape\":[2,2]},)json"
      R"json({\"name\":\"action_net.bias\",\"start\":12,\"end\":14,\"shape\":[2]}]}"},)json"
      R"json("mlp_extractor.policy_net.0.weight":{"dtype":"F32","shape":[2,3],"data_offsets":[0,24]},)json"
      R"json("mlp_extractor.policy_net.0.bias":{"dtype":"F32","shape":[2],"data_offsets":[24,32]},)json"
      R"json("action_net.weight":{"dtype":"F32","shape":[2,2],"data_offsets":[32,48]},)json"
      R"json("action_net.bias":{"dtype":"F32","shape":[2],"data_offsets":[48,56]}})json";
  while (header.size() % 8 != 0) header.push_back(' ');
  const std::string data = FloatBits({
      0xBFC00000, 0xBFA00000, 0xBF800000, 0xBF400000, 0xBF000000, 0xBE800000,  // weight 0
      0x00000000, 0x3E800000,                                                  // bias 0
      0x3F000000, 0x3F400000, 0x3F800000, 0x3FA00000,                          // action w
      0x3FC00000, 0x3FE00000,                                                  // action b
  });
  const std::string expected = HandBuiltFile(header, data);

  absl::StatusOr<std::string> bytes = PolicyToSafetensors(*policy);
  ASSERT_TRUE(bytes.ok()) << bytes.status();
  EXPECT_EQ(bytes->size(), expected.size());
  EXPECT_EQ(*bytes, expected);
  // Data starts 8-byte aligned, as the reference writer guarantees.
  EXPECT_EQ((bytes->size() - 56) % 8, 0u);
}

// What `safetensors.torch.save_file(model.policy.state_dict(), path)` would
// produce for a 2 -> 1 tanh -> 2 policy: no metadata, the critic's tensors
// too, header entries in arbitrary order, no padding.
std::string Sb3StyleFile(const std::string& action_weight_dtype = "F32",
                         const std::string& action_weight_shape = "[2,1]") {
  const std::string header =
      R"({"mlp_extractor.policy_net.0.bias":{"dtype":"F32","shape":[1],"data_offsets":[20,24]},)"
      R"("value_net.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[0,4]},)"
      R"("action_net.weight":{"dtype":")" + action_weight_dtype + R"(","shape":)" +
      action_weight_shape + R"(,"data_offsets":[24,32]},)"
      R"("action_net.bias":{"dtype":"F32","shape":[2],"data_offsets":[4,12]},)"
      R"("mlp_extractor.value_net.0.weight":{"dtype":"F32","shape":[1,2],"data_offsets":[32,40]},)"
      R"("mlp_extractor.policy_net.0.weight":{"dtype":"F32","shape":[1,2],"data_offsets":[12,20]}})";
  const std::string data = FloatBits({
      0x3F800000,              // value_net.weight 1.0
      0x00000000, 0x3F000000,  // action_net.bias 0, 0.5
      0x3F000000, 0xBE800000,  // policy_net.0.weight 0.5, -0.25
      0x3E000000,              // policy_net.0.bias 0.125
      0x40000000, 0xBF800000,  // action_net.weight 2, -1
      0x3F800000, 0x3F800000,  // mlp_extractor.value_net.0.weight
  });
  return HandBuiltFile(header, data);
}

TEST(PolicyFileTest, ImportsAHandBuiltSb3StateDictInferringTheArchitecture) {
  absl::StatusOr<MlpPolicy> policy = PolicyFromSafetensors(Sb3StyleFile());
  ASSERT_TRUE(policy.ok()) << policy.status();
  PolicyArchitecture expected;
  expected.observation_size = 2;
  expected.hidden_sizes = {1};
  expected.activation = Activation::kTanh;
  expected.action_count = 2;
  EXPECT_EQ(policy->architecture(), expected);

  const std::vector<float> obs = {1.0f, 2.0f};
  absl::StatusOr<Eigen::VectorXf> logits = policy->Logits(obs);
  ASSERT_TRUE(logits.ok());
  const double h = std::tanh(0.5 * 1.0 - 0.25 * 2.0 + 0.125);
  EXPECT_NEAR((*logits)[0], 2.0 * h + 0.0, 1e-6);
  EXPECT_NEAR((*logits)[1], -1.0 * h + 0.5, 1e-6);
}

TEST(PolicyFileTest, GenericParserReturnsTensorsInOffsetOrder) {
  absl::StatusOr<SafetensorsContents> contents = ParseSafetensors(Sb3StyleFile());
  ASSERT_TRUE(contents.ok()) << contents.status();
  std::vector<std::string> names;
  for (const SafetensorsTensor& tensor : contents->tensors) names.push_back(tensor.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "value_net.weight", "action_net.bias", "mlp_extractor.policy_net.0.weight",
                       "mlp_extractor.policy_net.0.bias", "action_net.weight",
                       "mlp_extractor.value_net.0.weight"}));
  EXPECT_EQ(contents->tensors[1].data, FloatBits({0x00000000, 0x3F000000}));
  EXPECT_TRUE(contents->metadata.empty());
}

TEST(PolicyFileTest, DefaultPolicyRoundTripsThroughAFileBitForBit) {
  PolicyArchitecture architecture;
  architecture.activation = Activation::kRelu;
  absl::StatusOr<MlpPolicy> policy = InitialPolicy(architecture, uint64_t{31});
  ASSERT_TRUE(policy.ok());
  const std::string path = ::testing::TempDir() + "/policy_roundtrip.safetensors";
  ASSERT_TRUE(WritePolicyFile(path, *policy).ok());
  absl::StatusOr<MlpPolicy> loaded = ReadPolicyFile(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->architecture(), architecture);
  EXPECT_EQ(loaded->layout(), policy->layout());
  EXPECT_EQ(EncodePolicy(*loaded), EncodePolicy(*policy));
  std::remove(path.c_str());
}

TEST(PolicyFileTest, ExpectedArchitectureMustAgreeWithTheFile) {
  const MlpPolicy policy = *InitialPolicy(PolicyArchitecture(), uint64_t{3});
  const std::string bytes = *PolicyToSafetensors(policy);
  PolicyArchitecture other;
  other.hidden_sizes = {64, 64};
  absl::StatusOr<MlpPolicy> loaded = PolicyFromSafetensors(bytes, other);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("25 -> 64 tanh -> 64 tanh -> 5"), absl::string_view::npos)
      << loaded.status();
  EXPECT_TRUE(PolicyFromSafetensors(bytes, PolicyArchitecture()).ok());
}

void ExpectRejected(const std::string& bytes, const std::string& fragment,
                    const std::optional<PolicyArchitecture>& expected = std::nullopt) {
  absl::StatusOr<MlpPolicy> policy = PolicyFromSafetensors(bytes, expected);
  ASSERT_FALSE(policy.ok()) << "accepted a file that should fail with '" << fragment << "'";
  EXPECT_EQ(policy.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(policy.status().message().find(fragment), absl::string_view::npos) << policy.status();
}

TEST(PolicyFileTest, TruncatedFilesAreRejected) {
  const std::string good = *PolicyToSafetensors(*InitialPolicy(TinyArchitecture(), uint64_t{1}));
  ExpectRejected(good.substr(0, 5), "at least 8");
  ExpectRejected(good.substr(0, 40), "header length");
  ExpectRejected(good.substr(0, good.size() - 1), "truncated");
}

TEST(PolicyFileTest, BadHeaderLengthIsRejected) {
  std::string bytes = *PolicyToSafetensors(*InitialPolicy(TinyArchitecture(), uint64_t{1}));
  std::string huge = LittleEndian64(uint64_t{1} << 40) + bytes.substr(8);
  ExpectRejected(huge, "header length");
  std::string zero = LittleEndian64(0) + bytes.substr(8);
  ExpectRejected(zero, "'{'");
  // One byte short: the JSON loses its closing brace.
  const uint64_t length = bytes.size() - 8 - 56;
  std::string shorter = LittleEndian64(length - 1) + bytes.substr(8);
  EXPECT_FALSE(PolicyFromSafetensors(shorter).ok());
}

TEST(PolicyFileTest, MalformedHeadersAreRejected) {
  ExpectRejected(HandBuiltFile("{\"a\":", ""), "safetensors header: line 1, column 6: syntax error while parsing value");
  ExpectRejected(HandBuiltFile("[1,2]", ""), "'{'");
  ExpectRejected(HandBuiltFile(R"({"__metadata__":{"format":3}})", ""), "expected a string");
  ExpectRejected(HandBuiltFile(R"({"action_net.bias":{"dtype":"F33","shape":[2],"data_offsets":[0,8]}})",
                               FloatBits({0, 0})),
                 "unknown safetensors dtype 'F33'");
  ExpectRejected(HandBuiltFile(R"({"action_net.bias":{"dtype":"F32","shape":[2],"data_offsets":[0,12]}})",
                               FloatBits({0, 0, 0})),
                 "needs 8");
  // A gap between two tensors.
  ExpectRejected(
      HandBuiltFile(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},)"
                    R"("b":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}})",
                    FloatBits({0, 0, 0})),
      "contiguous");
  // Bytes after the last tensor.
  ExpectRejected(HandBuiltFile(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})",
                               FloatBits({0, 0})),
                 "cover it exactly");
  ExpectRejected(HandBuiltFile(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4]}})",
                               FloatBits({0})),
                 "data_offsets");
}

TEST(PolicyFileTest, WrongDtypeIsRejected) {
  // F64 with a correctly sized buffer: valid safetensors, wrong for a policy.
  std::string file = Sb3StyleFile("F64");
  // The F64 tensor needs 16 bytes where the F32 one had 8; rebuild its header
  // offsets by hand.
  const std::string header =
      R"({"action_net.weight":{"dtype":"F64","shape":[2,1],"data_offsets":[0,16]},)"
      R"("action_net.bias":{"dtype":"F32","shape":[2],"data_offsets":[16,24]}})";
  const std::string data = FloatBits({0, 0x40000000, 0, 0xBFF00000, 0, 0x3F000000});
  ExpectRejected(HandBuiltFile(header, data), "dtype F64; expected F32");
  EXPECT_FALSE(PolicyFromSafetensors(file).ok());
}

TEST(PolicyFileTest, WrongShapeIsRejected) {
  PolicyArchitecture three_actions;
  three_actions.observation_size = 2;
  three_actions.hidden_sizes = {1};
  three_actions.action_count = 3;
  ExpectRejected(Sb3StyleFile(), "'action_net.weight' has shape [2,1]", three_actions);
  // A shape inconsistent with the architecture stored in the file's own metadata.
  std::string bytes = *PolicyToSafetensors(*InitialPolicy(TinyArchitecture(), uint64_t{1}));
  const std::string from = R"("action_net.weight":{"dtype":"F32","shape":[2,2])";
  const std::string to = R"("action_net.weight":{"dtype":"F32","shape":[4,1])";
  const size_t at = bytes.find(from);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, from.size(), to);
  ExpectRejected(bytes, "expects [2,2]");
}

TEST(PolicyFileTest, MissingExtraAndNonFiniteTensorsAreRejected) {
  ExpectRejected(HandBuiltFile(R"({"action_net.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[0,4]}})",
                               FloatBits({0x3F800000})),
                 "lacks tensor 'action_net.bias'");
  ExpectRejected(
      HandBuiltFile(R"({"action_net.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[0,4]},)"
                    R"("action_net.bias":{"dtype":"F32","shape":[1],"data_offsets":[4,8]},)"
                    R"("mlp_extractor.policy_net.2.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[8,12]}})",
                    FloatBits({0x3F800000, 0, 0})),
      "does not have");
  ExpectRejected(
      HandBuiltFile(R"({"action_net.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[0,4]},)"
                    R"("action_net.bias":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
                    FloatBits({0x7FC00000, 0})),
      "finite");
}

TEST(PolicyFileTest, MetadataClaimingHugeLayersIsRejectedBeforeAllocating) {
  // A 1e9 x 1e9 layer would need 4 EB; the tensors present are tiny.
  const std::string header =
      R"({"__metadata__":{"architecture":"{\"observation_size\":1,\"hidden_sizes\":[1000000000,1000000000],\"activation\":\"tanh\",\"action_count\":1}"},)"
      R"("action_net.weight":{"dtype":"F32","shape":[1,1],"data_offsets":[0,4]},)"
      R"("action_net.bias":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})";
  ExpectRejected(HandBuiltFile(header, FloatBits({0x3F800000, 0})),
                 "lacks tensor 'mlp_extractor.policy_net.0.weight'");
}

TEST(PolicyFileTest, MissingFileIsNotFound) {
  absl::StatusOr<MlpPolicy> policy = ReadPolicyFile("/nonexistent/dir/policy.safetensors");
  ASSERT_FALSE(policy.ok());
  EXPECT_EQ(policy.status().code(), absl::StatusCode::kNotFound);
}

TEST(SafetensorsTest, SerializerRejectsInconsistentTensors) {
  SafetensorsContents contents;
  contents.tensors.push_back({"a", "F32", {3}, FloatBits({0, 0})});
  EXPECT_FALSE(SerializeSafetensors(contents).ok());
  contents.tensors = {{"a", "F32", {1}, FloatBits({0})}, {"a", "F32", {1}, FloatBits({0})}};
  EXPECT_FALSE(SerializeSafetensors(contents).ok());
  contents.tensors = {{"__metadata__", "F32", {1}, FloatBits({0})}};
  EXPECT_FALSE(SerializeSafetensors(contents).ok());
}

TEST(SafetensorsTest, EmptyFileMatchesTheReferenceEncoding) {
  // "{}" padded with six spaces to 8 bytes.
  const std::string expected = LittleEndian64(8) + "{}      ";
  absl::StatusOr<std::string> bytes = SerializeSafetensors(SafetensorsContents());
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(*bytes, expected);
  EXPECT_TRUE(ParseSafetensors(expected).ok());
}

}  // namespace
}  // namespace neuroaction::policy
