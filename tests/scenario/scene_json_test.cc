#include "common/scenario/scene_json.h"

#include <fstream>
#include <iterator>
#include <string>

#include "gtest/gtest.h"

namespace neuroaction::scenario {
namespace {

std::string ReadCorpusFile(const std::string& name) {
  std::ifstream in(std::string(NEUROACTION_TEST_DATA_DIR) + "/../fuzz/corpus/scenario_fuzzer/" + name,
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Found by scenario_fuzzer: a vehicle's "action" without "steering" aborted
// the loader (a StatusOr dereferenced without a check).
TEST(ParseScenarioTest, ActionWithoutSteeringIsAnErrorNamingTheField) {
  const std::string text = ReadCorpusFile("crash-action-without-steering.json");
  ASSERT_FALSE(text.empty());
  const absl::StatusOr<Scenario> scenario = ParseScenario(text, "s.json");
  ASSERT_FALSE(scenario.ok());
  EXPECT_EQ(scenario.status().message(), "s.json: initial.vehicles[0].action: missing field 'steering'");
}

TEST(ParseScenarioTest, MissingTopLevelFieldIsNamedWithoutAnEmptyPath) {
  const absl::StatusOr<Scenario> scenario = ParseScenario(R"({"config": {}, "actions": []})", "s.json");
  ASSERT_FALSE(scenario.ok());
  EXPECT_EQ(scenario.status().message(), "s.json: missing field 'initial'");
}

TEST(ParseScenarioTest, ValidSeedLoads) {
  const absl::StatusOr<Scenario> scenario = ParseScenario(ReadCorpusFile("small.json"), "small.json");
  ASSERT_TRUE(scenario.ok()) << scenario.status();
  EXPECT_EQ(scenario->initial.vehicles.size(), 3u);
  EXPECT_EQ(scenario->actions, (std::vector<int>{1, 3, 0}));
}

}  // namespace
}  // namespace neuroaction::scenario
