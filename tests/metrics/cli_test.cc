// Runs the hv and stats subcommands as a user would (the real `neuroaction`
// binary) and compares what they print with the library.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/metrics/hypervolume.h"
#include "common/metrics/rank_sum_test.h"
#include "common/metrics/sample_statistics.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/binary_test.h"

namespace neuroaction::metrics {
namespace {

using ::testing::HasSubstr;

using testing::CommandResult;

class MetricsCliTest : public testing::BinaryTest {
 protected:
  CommandResult Execute(const std::string& arguments) const { return RunTool(arguments); }
};

TEST_F(MetricsCliTest, HvReadsObjectiveColumnsByNameAndPrintsTheExactDouble) {
  // Columns out of order, a decision column, a dominated row, a row outside
  // the reference point and a duplicate.
  const std::string csv = Write("front.csv",
                                "x1,f2,f1\n"
                                "0.5,0.8,0.1\n"
                                "0.1,0.3,0.35\n"
                                "0.7,0.45,0.4\n"
                                "0.2,0.1,0.9\n"
                                "0.9,0.1,0.9\n"
                                "0.3,0.05,1.3\n");
  const CommandResult run = Execute("hv --ref 1.1,1.0 " + csv);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  PointSet points(6, 2);
  points << 0.1, 0.8, 0.35, 0.3, 0.4, 0.45, 0.9, 0.1, 0.9, 0.1, 1.3, 0.05;
  const absl::StatusOr<double> expected = Hypervolume(points, Eigen::Vector2d(1.1, 1.0));
  ASSERT_TRUE(expected.ok());
  // Shortest round-trip form: the printed value is the double itself.
  EXPECT_EQ(std::strtod(run.out.c_str(), nullptr), *expected) << run.out;
  EXPECT_EQ(run.out.back(), '\n');
  // Staircase (0.1, 0.8), (0.35, 0.3), (0.9, 0.1); horizontal strips to f1 = 1.1.
  EXPECT_NEAR(*expected, 1.0 * 0.2 + 0.75 * 0.5 + 0.2 * 0.2, 1e-12);
}

TEST_F(MetricsCliTest, HvReportsBadInputOnStderrWithNonZeroExit) {
  const std::string good = Write("good.csv", "f1,f2\n0.5,0.5\n");
  {
    const CommandResult run = Execute("hv --ref 1,1 " + Path("missing.csv"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("missing.csv"));
    EXPECT_TRUE(run.out.empty());
  }
  {
    const CommandResult run = Execute("hv --ref 1,1 " + Write("no_objectives.csv", "x1,x2\n0.5,0.5\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("no objective columns"));
  }
  {
    const CommandResult run = Execute("hv --ref 1,1 " + Write("gap.csv", "f1,f3\n0.5,0.5\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("no column f2"));
  }
  {
    const CommandResult run = Execute("hv --ref 1,1,1 " + good);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("--ref has 3 values"));
  }
  {
    const CommandResult run = Execute("hv --ref 1,x " + good);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("--ref value 2 'x'"));
  }
  {
    const CommandResult run = Execute("hv " + good);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("--ref is required"));
  }
  {
    const CommandResult run = Execute("hv --ref 1,1 " + Write("bad_cell.csv", "f1,x1,f2\n0.5,1,0.5\n0.2,abc,0.7\n0.3,2,0.2x\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("row 3 (line 4), column f2: '0.2x' is not a finite number"));
  }
  {
    const CommandResult run = Execute("hv --ref 1,1 " + Write("short_row.csv", "f1,f2\n0.5,0.5\n0.5\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("row 2 (line 3) has 1 cells"));
  }
  {
    const CommandResult run = Execute("hv --ref 0.5,1 " + good);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("no point strictly dominates the reference point (0.5, 1)"));
  }
}

TEST_F(MetricsCliTest, StatsPrintsMediansIqrsAndPValueOneALine) {
  const std::vector<double> a = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> b = {1.15, 0.88, 0.90, 0.74, 1.21};
  std::string a_text, b_text;
  for (double x : a) a_text += std::to_string(x) + "\n";
  for (double y : b) b_text += "  " + std::to_string(y) + "\r\n\n";  // blank lines, CRLF, spaces
  const CommandResult run = Execute("stats --a " + Write("a.txt", a_text) + " --b " + Write("b.txt", b_text));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream lines(run.out);
  std::vector<double> printed;
  for (std::string line; std::getline(lines, line);) printed.push_back(std::strtod(line.c_str(), nullptr));
  ASSERT_EQ(printed.size(), 5u) << run.out;
  EXPECT_EQ(printed[0], *Median(a));
  EXPECT_EQ(printed[1], *InterquartileRange(a));
  EXPECT_EQ(printed[2], *Median(b));
  EXPECT_EQ(printed[3], *InterquartileRange(b));
  EXPECT_EQ(printed[4], WilcoxonRankSumTest(a, b)->p_value);
  EXPECT_DOUBLE_EQ(printed[0], (1.38 + 1.45) / 2);
  EXPECT_DOUBLE_EQ(printed[2], 0.90);
}

TEST_F(MetricsCliTest, StatsReportsBadInputOnStderrWithNonZeroExit) {
  const std::string good = Write("good.txt", "1\n2\n3\n");
  {
    const CommandResult run = Execute("stats --a " + good);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("--a and --b are required"));
  }
  {
    const CommandResult run = Execute("stats --a " + good + " --b " + Path("nope.txt"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("nope.txt"));
  }
  {
    const CommandResult run = Execute("stats --a " + good + " --b " + Write("bad.txt", "1\n\n2,5\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("line 3: '2,5' is not a finite number"));
  }
  {
    const CommandResult run = Execute("stats --a " + good + " --b " + Write("empty.txt", "\n\n"));
    EXPECT_NE(run.exit_code, 0);
    EXPECT_THAT(run.err, HasSubstr("holds no numbers"));
  }
}

}  // namespace
}  // namespace neuroaction::metrics
