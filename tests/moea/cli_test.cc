// Runs `moea solve` as a user would, through the real `neuroaction` binary,
// and checks the CSV and JSON it
// produces against the library.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "gtest/gtest.h"
#include "tests/support/binary_test.h"
#include "nlohmann/json.hpp"

namespace neuroaction::moea {
namespace {

using testing::CommandResult;

class MoeaCliTest : public testing::BinaryTest {
 protected:
  CommandResult Execute(const std::string& arguments) const { return RunTool(arguments); }
  static std::string Slurp(const std::string& path) { return testing::ReadText(path); }
};

TEST_F(MoeaCliTest, SolveWritesPopulationCsvAndQualityJson) {
  const std::string csv = Path("front.csv");
  // The registry's population rule, as in the coordinator: 50 -> 45 Das-Dennis points.
  CommandResult run = Execute("moea solve --problem dtlz2 --objectives 3 --algorithm nsga3 --population 50 "
                              "--generations 30 --seed 4 --out " + csv);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json line = nlohmann::json::parse(run.out);
  EXPECT_EQ(line["problem"], "dtlz2");
  EXPECT_EQ(line["algorithm"], "nsga3");
  EXPECT_EQ(line["objectives"], 3);
  EXPECT_EQ(line["variables"], 12);
  EXPECT_EQ(line["population"], 45);
  EXPECT_EQ(line["generations"], 30);
  EXPECT_EQ(line["evaluations"], 30 * 45);
  EXPECT_EQ(line["seed"], 4);
  EXPECT_EQ(line["hv_reference"], (std::vector<double>{1.1, 1.1, 1.1}));
  // Closed form: 1.1^3 - pi / 6.
  EXPECT_NEAR(line["front_hv"].get<double>(), 1.331 - 3.14159265358979 / 6.0, 1e-12);
  EXPECT_GT(line["hv"].get<double>(), 0.0);
  EXPECT_LT(line["hv"].get<double>(), line["front_hv"].get<double>());
  EXPECT_GT(line["igd"].get<double>(), 0.0);
  EXPECT_LE(line["igd_plus"].get<double>(), line["igd"].get<double>());

  const std::vector<std::string> rows = absl::StrSplit(Slurp(csv), '\n', absl::SkipEmpty());
  ASSERT_EQ(rows.size(), 46u);
  EXPECT_EQ(rows[0], "f1,f2,f3,x1,x2,x3,x4,x5,x6,x7,x8,x9,x10,x11,x12");
  EXPECT_EQ(std::vector<std::string>(absl::StrSplit(rows[1], ',')).size(), 15u);

  // The hv subcommand on the written file agrees with the reported hv.
  CommandResult hv = Execute("hv --ref 1.1,1.1,1.1 " + csv);
  ASSERT_EQ(hv.exit_code, 0) << hv.err;
  EXPECT_NEAR(std::stod(hv.out), line["hv"].get<double>(), 1e-12);
}

TEST_F(MoeaCliTest, SameSeedSameOutput) {
  const std::string args = "moea solve --problem zdt3 --algorithm nsga2 --population 20 --generations 15 --seed 9 ";
  ASSERT_EQ(Execute(args + "--out " + Path("a.csv")).exit_code, 0);
  ASSERT_EQ(Execute(args + "--out " + Path("b.csv")).exit_code, 0);
  EXPECT_EQ(Slurp(Path("a.csv")), Slurp(Path("b.csv")));
  const std::string other = "moea solve --problem zdt3 --algorithm nsga2 --population 20 --generations 15 --seed 10 ";
  ASSERT_EQ(Execute(other + "--out " + Path("c.csv")).exit_code, 0);
  EXPECT_NE(Slurp(Path("a.csv")), Slurp(Path("c.csv")));
}

TEST_F(MoeaCliTest, Dtlz1UsesHalfUnitReferencePoint) {
  CommandResult run = Execute("moea solve --problem dtlz1 --algorithm nsga2 --population 12 --generations 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json line = nlohmann::json::parse(run.out);
  EXPECT_EQ(line["hv_reference"], (std::vector<double>{0.55, 0.55, 0.55}));
  EXPECT_EQ(line["seed"], 1);  // the documented default
}

TEST_F(MoeaCliTest, BadInputIsReportedWithExitCode2) {
  struct Case {
    std::string arguments;
    std::string message;
  };
  for (const Case& c : std::vector<Case>{
           {"moea solve --problem zdt9 --algorithm nsga2", "unknown problem 'zdt9'"},
           {"moea solve --problem zdt1 --algorithm spea2", "unknown algorithm 'spea2'"},
           {"moea solve --problem zdt1 --algorithm nsga2 --generations 0", "--generations is 0"},
           {"moea solve --problem zdt1 --objectives 3 --algorithm nsga2", "zdt1 has 2 objectives"},
           {"moea solve --problem zdt1 --algorithm nsga2 --population 1", "population size is 1"},
           {"moea solve --algorithm nsga2", "--problem is required"},
           {"moea optimise --problem zdt1", "usage: neuroaction moea solve"},
       }) {
    CommandResult run = Execute(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
    EXPECT_TRUE(run.out.empty()) << c.arguments;
  }
}

}  // namespace
}  // namespace neuroaction::moea
