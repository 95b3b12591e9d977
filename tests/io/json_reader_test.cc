// The bounded JSON reader: limits refused at the offending byte with its
// line and column, duplicate keys refused, bad values quoted by an excerpt.
#include "common/io/json_reader.h"

#include <string>

#include "common/io/excerpt.h"
#include "gtest/gtest.h"

namespace neuroaction::io {
namespace {

std::string Error(const std::string& text, const JsonLimits& limits = {}) {
  const absl::StatusOr<nlohmann::json> parsed = ParseJson(text, "in.json", limits);
  EXPECT_FALSE(parsed.ok()) << text.substr(0, 100);
  // The check-only path gives the same verdict.
  EXPECT_EQ(CheckJson(text, "in.json", limits), parsed.status());
  return std::string(parsed.status().message());
}

TEST(JsonReader, ParsesWhatNlohmannParses) {
  const std::string text = R"({"a": [1, -2, 3.5, "x", true, null, {"b": {}}], "c": 18446744073709551615})";
  const absl::StatusOr<nlohmann::json> parsed = ParseJson(text, "in.json");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(*parsed, nlohmann::json::parse(text));
  EXPECT_TRUE(CheckJson(text, "in.json").ok());
}

TEST(JsonReader, DeepNestingIsRefusedWithoutRecursion) {
  // 100,000 levels: nlohmann's DOM would take them and dump() would then
  // overflow the stack.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(Error(deep), "in.json: line 1, column 65: nesting deeper than 64 levels of arrays and objects");
  const std::string nested_object = "{\n  \"config\": " + std::string(100, '[');
  EXPECT_EQ(Error(nested_object, JsonLimits{.max_depth = 3}),
            "in.json: line 2, column 15: nesting deeper than 3 levels of arrays and objects");
}

TEST(JsonReader, DuplicateKeysAreAnError) {
  EXPECT_EQ(Error(R"({"policy": {"hidden_sizes": [8]},
 "policy": {"hidden_sizes": [16]}})"),
            "in.json: line 2, column 9: duplicate key \"policy\" (a key may appear once per object)");
  // Equal after unescaping is equal.
  EXPECT_EQ(Error(R"({"a": 1, "\u0061": 2})"),
            "in.json: line 1, column 17: duplicate key \"a\" (a key may appear once per object)");
  // The same key in different objects is fine.
  EXPECT_TRUE(ParseJson(R"({"a": {"a": 1}, "b": {"a": 2}})", "in.json").ok());
}

TEST(JsonReader, LongStringsAreRefusedAndQuotedByAnExcerpt) {
  const std::string value(size_t{2} << 20, 'v');
  const std::string message = Error("{\"name\": \"" + value + "\"}");
  EXPECT_EQ(message, "in.json: line 1, column 2097163: a string of 2097152 bytes (\"" + std::string(40, 'v') +
                         "...\"): at most 1048576 are accepted");
  EXPECT_EQ(Error("{\"" + std::string(2000, 'k') + "\": 1}"),
            "in.json: line 1, column 2003: a key of 2000 bytes (\"" + std::string(40, 'k') +
                "...\"): at most 1024 are accepted");
}

TEST(JsonReader, ArrayObjectAndValueCountsAreCapped) {
  EXPECT_EQ(Error("[1, 2, 3, 4]", JsonLimits{.max_array_elements = 3}),
            "in.json: line 1, column 11: an array with more than 3 elements");
  EXPECT_EQ(Error(R"({"a": 1, "b": 2, "c": 3})", JsonLimits{.max_object_members = 2}),
            "in.json: line 1, column 20: an object with more than 2 members");
  EXPECT_EQ(Error("[[1], [2]]", JsonLimits{.max_values = 4}), "in.json: line 1, column 8: more than 4 values in one document");
}

TEST(JsonReader, SyntaxErrorsGiveLineColumnAndAShortLastRead) {
  EXPECT_EQ(Error("{\n  \"a\": tru\n}"),
            "in.json: line 2, column 11: syntax error while parsing value - invalid literal; last read: '\"a\": tru<U+000A>'");
  EXPECT_EQ(Error(""), "in.json: line 1, column 1: syntax error while parsing value - unexpected end of input; "
                       "expected '[', '{', or a literal");
  EXPECT_EQ(Error("{} x"), "in.json: line 1, column 4: syntax error while parsing value - invalid literal; "
                           "last read: '{} x'; expected end of input");
  // An unterminated 1 MB string: the token nlohmann reports is cut short.
  const std::string message = Error("[\"" + std::string(1 << 20, 's'));
  EXPECT_LT(message.size(), 200u) << message.substr(0, 300);
  EXPECT_NE(message.find("last read: '\"" + std::string(39, 's') + "...'"), std::string::npos) << message;
}

TEST(Excerpt, CutsLongTextAtACharacterBoundary) {
  EXPECT_EQ(Excerpt("short"), "short");
  EXPECT_EQ(Excerpt(std::string(41, 'a')), std::string(40, 'a') + "...");
  // "é" is two bytes; a cut through it backs off to before it.
  EXPECT_EQ(Excerpt(std::string(39, 'a') + "\xc3\xa9" + "b"), std::string(39, 'a') + "...");
}

}  // namespace
}  // namespace neuroaction::io
