// RETURN_IF_ERROR and ASSIGN_OR_RETURN return the first error unchanged,
// evaluate their expression once and hand over (move-only) values.
#include "common/status/status_macros.h"

#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"

namespace neuroaction {
namespace {

absl::Status Check(int value, std::vector<int>& seen) {
  seen.push_back(value);
  if (value < 0) return absl::InvalidArgumentError(absl::StrCat("value = ", value, ": expected >= 0"));
  return absl::OkStatus();
}

absl::Status CheckAll(const std::vector<int>& values, std::vector<int>& seen) {
  for (int value : values) RETURN_IF_ERROR(Check(value, seen));
  return absl::OkStatus();
}

TEST(StatusMacros, ReturnIfErrorStopsAtTheFirstError) {
  std::vector<int> seen;
  EXPECT_TRUE(CheckAll({1, 2}, seen).ok());
  EXPECT_EQ(seen, (std::vector<int>{1, 2}));
  seen.clear();
  const absl::Status status = CheckAll({1, -2, -3, 4}, seen);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "value = -2: expected >= 0");
  EXPECT_EQ(seen, (std::vector<int>{1, -2}));
}

absl::StatusOr<std::unique_ptr<int>> Box(int value, int& calls) {
  ++calls;
  if (value < 0) return absl::OutOfRangeError(absl::StrCat("no box for ", value));
  return std::make_unique<int>(value);
}

// Declares, assigns to an existing variable, and returns from a StatusOr function.
absl::StatusOr<int> SumOfBoxes(int a, int b, int& calls) {
  ASSIGN_OR_RETURN(std::unique_ptr<int> first, Box(a, calls));
  std::unique_ptr<int> second;
  ASSIGN_OR_RETURN(second, Box(b, calls));
  return *first + *second;
}

TEST(StatusMacros, AssignOrReturnMovesTheValueOrReturnsTheError) {
  int calls = 0;
  absl::StatusOr<int> sum = SumOfBoxes(2, 3, calls);
  ASSERT_TRUE(sum.ok()) << sum.status();
  EXPECT_EQ(*sum, 5);
  EXPECT_EQ(calls, 2);

  calls = 0;
  sum = SumOfBoxes(-1, 3, calls);
  EXPECT_EQ(sum.status(), absl::OutOfRangeError("no box for -1"));
  EXPECT_EQ(calls, 1);

  calls = 0;
  sum = SumOfBoxes(1, -7, calls);
  EXPECT_EQ(sum.status(), absl::OutOfRangeError("no box for -7"));
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace neuroaction
