// The report, select and drive commands end to end on the smoke suite made
// by the real binary (`neuroaction experiment --suite smoke`: nsga2 and moead
// x 2 runs of 3 small generations, 4 test seeds, a 3-policy MORL-PG baseline).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/metrics/rank_sum_test.h"
#include "common/metrics/sample_statistics.h"
#include "common/problem/problem_spec_hash.h"
#include "common/render/surface.h"
#include "coordinator/report/run_directory.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"

namespace neuroaction {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::ReadText;

const std::vector<std::string> kAlgorithms = {"nsga2", "moead"};
constexpr int kRuns = 2;
constexpr size_t kTestSeeds = 4;

fs::path StudyRoot() { return fs::temp_directory_path() / absl::StrCat("neuroaction_report_cli_", ::getpid()); }

// Runs a command line; stdout and stderr captured.
CommandResult RunCommand(const std::string& command_line) {
  const fs::path out = StudyRoot() / ".stdout";
  const fs::path err = StudyRoot() / ".stderr";
  const int status = std::system(("{ " + command_line + " ; } >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(out), ReadText(err)};
}

std::string Tool(const std::string& arguments) { return absl::StrCat(NEUROACTION_BIN_DIR, "/neuroaction ", arguments); }

nlohmann::json Summary(const std::string& algorithm, int k) {
  return nlohmann::json::parse(
      ReadText(StudyRoot() / "study" / "runs" / algorithm / absl::StrCat("seed-", k) / "summary.json"));
}

std::vector<std::vector<std::string>> ReadCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(ReadText(path));
  for (std::string line; std::getline(text, line);) {
    rows.push_back(absl::StrSplit(line, ','));
  }
  return rows;
}

double Number(const std::string& cell) {
  double value = 0;
  EXPECT_TRUE(absl::SimpleAtod(cell, &value)) << "'" << cell << "'";
  return value;
}

class ReportCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(StudyRoot());
    fs::create_directories(StudyRoot());
    report_ = new CommandResult{};  // stays failed (exit -1) if the suite cannot be made
    const CommandResult suite =
        RunCommand(Tool("experiment --suite smoke --local-workers 2 --out " + (StudyRoot() / "study").string()));
    ASSERT_EQ(suite.exit_code, 0) << suite.err;
    *report_ = RunCommand(Tool("report " + (StudyRoot() / "study").string()));
  }
  static void TearDownTestSuite() {
    delete report_;
    fs::remove_all(StudyRoot());
  }

  static fs::path ReportDir() { return StudyRoot() / "study" / "report"; }
  static CommandResult* report_;
};

CommandResult* ReportCliTest::report_ = nullptr;

TEST_F(ReportCliTest, ReportSucceedsAndSaysWhatItWrote) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  EXPECT_NE(report_->err.find("report: reading the runs of"), std::string::npos) << report_->err;
  EXPECT_NE(report_->err.find("report.html"), std::string::npos) << report_->err;
}

TEST_F(ReportCliTest, Table1HoldsEveryAlgorithmWithMediansAndIqrsOfItsRuns) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  const auto rows = ReadCsv(ReportDir() / "table1.csv");
  ASSERT_EQ(rows.size(), kAlgorithms.size() + 1);
  EXPECT_EQ(absl::StrJoin(rows[0], ","),
            "algorithm,runs,median_hv_train,iqr_hv_train,p_train,mark_train,median_hv_test,iqr_hv_test,p_test,mark_test");
  std::set<std::string> seen;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), 10u);
    seen.insert(row[0]);
    EXPECT_EQ(row[1], absl::StrCat(kRuns));
    std::vector<double> train, test;
    for (int k = 0; k < kRuns; ++k) {
      train.push_back(Summary(row[0], k)["hv_train"].get<double>());
      test.push_back(Summary(row[0], k)["hv_test"].get<double>());
    }
    EXPECT_EQ(Number(row[2]), *metrics::Median(train)) << row[0];
    EXPECT_EQ(Number(row[3]), *metrics::InterquartileRange(train)) << row[0];
    EXPECT_EQ(Number(row[6]), *metrics::Median(test)) << row[0];
    EXPECT_EQ(Number(row[7]), *metrics::InterquartileRange(test)) << row[0];
    for (const int p : {4, 8}) {
      const std::string& mark = row[static_cast<size_t>(p + 1)];
      if (mark == "best") {
        EXPECT_EQ(row[static_cast<size_t>(p)], "");
      } else {
        const double value = Number(row[static_cast<size_t>(p)]);
        EXPECT_GE(value, 0);
        EXPECT_LE(value, 1);
        if (value >= 0.05) {
          EXPECT_EQ(mark, "=");
        } else {
          EXPECT_TRUE(mark == "+" || mark == "-") << mark;
        }
      }
    }
  }
  EXPECT_EQ(seen, std::set<std::string>(kAlgorithms.begin(), kAlgorithms.end()));
  // Exactly one best per set.
  for (const size_t mark : {5u, 9u}) {
    int best = 0;
    for (size_t r = 1; r < rows.size(); ++r) best += rows[r][mark] == "best";
    EXPECT_EQ(best, 1);
  }
}

TEST_F(ReportCliTest, Table2HasTheNsga2RowAndTheDocumentsCarryBothTables) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  const auto rows = ReadCsv(ReportDir() / "table2.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(absl::StrJoin(rows[0], ","),
            "method,runs,median_hv_train,iqr_hv_train,cv_hv_train,median_hv_test,iqr_hv_test,cv_hv_test,episodes");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][0], "nsga2");
  EXPECT_EQ(Number(rows[1][8]), Summary("nsga2", 0)["training_episodes"].get<double>());
  EXPECT_EQ(rows[2][0], "morl-pg");
  // Equal sample cost: the baseline used as many training episodes as an evolutionary run.
  EXPECT_EQ(rows[2][8], rows[1][8]);
  const std::string markdown = ReadText(ReportDir() / "report.md");
  EXPECT_NE(markdown.find("| NSGA-II | 2 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| MOEA/D | 2 |"), std::string::npos);
  EXPECT_NE(markdown.find("| MORL-PG | 2 |"), std::string::npos);
  EXPECT_NE(markdown.find("1.12e+05"), std::string::npos) << "the paper's NSGA-II median beside ours";
  const std::string latex = ReadText(ReportDir() / "tables.tex");
  EXPECT_NE(latex.find("\\begin{tabular}"), std::string::npos);
  EXPECT_NE(latex.find("MOEA/D & 2 &"), std::string::npos) << latex;
}

// A PNG of at least 300 x 200 pixels with more than a few colours.
void ExpectRealPng(const fs::path& path) {
  const std::string name = path.filename().string();
  const std::string bytes = ReadText(path);
  ASSERT_GE(bytes.size(), 33u) << name;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  EXPECT_EQ(bytes.substr(12, 4), "IHDR") << name;
  const absl::StatusOr<render::SurfacePtr> image = render::ReadPng(path.string());
  ASSERT_TRUE(image.ok()) << image.status();
  const int width = cairo_image_surface_get_width(image->get());
  const int height = cairo_image_surface_get_height(image->get());
  EXPECT_GE(width, 300) << name;
  EXPECT_GE(height, 200) << name;
  std::set<uint32_t> colours;
  for (int y = 0; y < height; y += 3) {
    for (int x = 0; x < width; x += 3) {
      const render::Pixel p = render::PixelAt(image->get(), x, y);
      colours.insert(uint32_t{p.r} << 16 | uint32_t{p.g} << 8 | p.b);
    }
  }
  EXPECT_GE(colours.size(), 8u) << name << " is nearly one colour";
}

size_t InlinedImages(const std::string& html) {
  size_t images = 0;
  for (size_t at = html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = html.find("src=\"data:image/png;base64,", at + 1)) {
    ++images;
  }
  return images;
}

TEST_F(ReportCliTest, FiguresAreRealPngsWithContent) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  for (const char* name : {"hv_over_evaluations.png", "dispersion.png", "fronts_3d.png", "fronts_speed_right_lane.png",
                           "policy_knee.png", "policy_fastest.png", "policy_right_lane.png"}) {
    ExpectRealPng(ReportDir() / name);
  }
  EXPECT_FALSE(fs::exists(ReportDir() / "budget.csv")) << "only with --compare-with";
}

TEST_F(ReportCliTest, HtmlIsOneSelfContainedPage) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  const std::string html = ReadText(ReportDir() / "report.html");
  EXPECT_EQ(InlinedImages(html), 7u);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_NE(html.find("<table>"), std::string::npos);
}

TEST_F(ReportCliTest, SelectReturnsAMemberOfTheBestRunsFront) {
  const std::string study = (StudyRoot() / "study").string();
  for (const std::string& rule : {std::string("--knee"), std::string("--prefer speed=0.7,right_lane=0.3"),
                                  std::string("--prefer speed=1 --on train"), std::string("--max collision=1")}) {
    const CommandResult select = RunCommand(Tool("select " + study + "/runs/nsga2 " + rule));
    ASSERT_EQ(select.exit_code, 0) << rule << ": " << select.err;
    const nlohmann::json line = nlohmann::json::parse(select.out);
    const nlohmann::json summary = nlohmann::json::parse(ReadText(fs::path(line["run"].get<std::string>()) / "summary.json"));
    const int id = line["id"].get<int>();
    ASSERT_GE(id, 0);
    ASSERT_LT(id, static_cast<int>(summary["front_test"].size()));
    EXPECT_EQ(line["train"], summary["front_train"][static_cast<size_t>(id)]) << rule;
    EXPECT_EQ(line["test"], summary["front_test"][static_cast<size_t>(id)]) << rule;
    EXPECT_TRUE(fs::exists(line["path"].get<std::string>())) << line["path"];
    // The best nsga2 run by the hypervolume of the --on set.
    const char* key = rule.find("--on train") != std::string::npos ? "hv_train" : "hv_test";
    const double hv = summary[key].get<double>();
    for (int k = 0; k < kRuns; ++k) EXPECT_GE(hv, Summary("nsga2", k)[key].get<double>()) << rule;
  }
  const CommandResult bad = RunCommand(Tool("select " + study + " --prefer lane=1"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'lane=1' is not OBJECTIVE=NUMBER"), std::string::npos) << bad.err;
  const CommandResult impossible = RunCommand(Tool("select " + study + " --max collision=-1"));
  EXPECT_EQ(impossible.exit_code, 1);
  EXPECT_NE(impossible.err.find("no policy of the front has collision <= -1"), std::string::npos) << impossible.err;
}

void ExpectDriveReproducesFrontTest(const fs::path& run) {
  const nlohmann::json summary = nlohmann::json::parse(ReadText(run / "summary.json"));
  ASSERT_GT(summary["front_test"].size(), 0u);
  for (size_t id = 0; id < summary["front_test"].size(); ++id) {
    const CommandResult drive = RunCommand(Tool(absl::StrCat("drive --policy ", (run / "policies").string(), "/", id,
                                                      ".safetensors --test-seeds ", run.string())));
    ASSERT_EQ(drive.exit_code, 0) << drive.err;
    const std::vector<std::string> lines = absl::StrSplit(drive.out, '\n', absl::SkipEmpty());
    ASSERT_EQ(lines.size(), kTestSeeds + 1);
    for (size_t e = 0; e < kTestSeeds; ++e) {
      const nlohmann::json episode = nlohmann::json::parse(lines[e]);
      for (const char* key : {"seed", "length", "speed", "right_lane", "collision"}) {
        EXPECT_TRUE(episode.contains(key)) << lines[e];
      }
      EXPECT_GE(episode["seed"].get<uint64_t>(), uint64_t{1} << 31) << "a test seed";
    }
    const nlohmann::json objectives = nlohmann::json::parse(lines.back())["objectives"];
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(objectives[k].get<double>(), summary["front_test"][id][k].get<double>())
          << run << " policy " << id << " objective " << k;
    }
  }
}

TEST_F(ReportCliTest, DriveOnARunsTestSeedsReproducesItsFrontTestBitForBit) {
  ExpectDriveReproducesFrontTest(StudyRoot() / "study" / "runs" / "moead" / "seed-1");
  // The baseline's ReLU policies and its "morl-pg" config too.
  ExpectDriveReproducesFrontTest(StudyRoot() / "study" / "baseline" / "morl-pg" / "seed-0");
}

TEST_F(ReportCliTest, DriveRendersAndRejectsBadInput) {
  const fs::path run = StudyRoot() / "study" / "runs" / "nsga2" / "seed-0";
  const fs::path out = StudyRoot() / "drive_render";
  const CommandResult drive = RunCommand(Tool(absl::StrCat("drive --policy ", (run / "policies" / "0.safetensors").string(),
                                                    " --seeds 7,8 --render ", out.string())));
  ASSERT_EQ(drive.exit_code, 0) << drive.err;
  EXPECT_EQ(std::count(drive.out.begin(), drive.out.end(), '\n'), 3);
  EXPECT_TRUE(fs::exists(out / "seed-7.png"));
  EXPECT_TRUE(fs::exists(out / "seed-8.png"));
  const CommandResult bad = RunCommand(Tool(absl::StrCat("drive --policy ", (run / "policies" / "0.safetensors").string(),
                                                  " --seeds 7,x")));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--seeds: 'x' is not a seed"), std::string::npos) << bad.err;
  const CommandResult both = RunCommand(Tool("drive --policy p.safetensors --seeds 1 --test-seeds " + run.string()));
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("exactly one of --seeds and --test-seeds"), std::string::npos) << both.err;
}

TEST_F(ReportCliTest, AnIncompleteRunIsNamed) {
  const fs::path copy = StudyRoot() / "incomplete";
  fs::copy(StudyRoot() / "study", copy, fs::copy_options::recursive);
  fs::remove_all(copy / "report");
  fs::remove(copy / "runs" / "moead" / "seed-1" / "summary.json");
  fs::remove_all(copy / "baseline" / "morl-pg" / "seed-0");
  const CommandResult report = RunCommand(Tool("report " + copy.string()));
  EXPECT_EQ(report.exit_code, 1);
  EXPECT_NE(report.err.find((copy / "runs" / "moead" / "seed-1").string() + "' is incomplete: no summary.json"),
            std::string::npos)
      << report.err;
  EXPECT_NE(report.err.find((copy / "baseline" / "morl-pg" / "seed-0").string() + "' does not exist"),
            std::string::npos)
      << report.err;
  EXPECT_FALSE(fs::exists(copy / "report" / "table1.csv"));
}

// A second study of the smoke suite's problem at twice its budget, nsga2
// only, to compare with the smoke study (`report --compare-with`); made once.
fs::path LargerStudy() {
  const fs::path larger = StudyRoot() / "larger";
  if (fs::exists(larger / "suite.json")) return larger;
  const fs::path suite = StudyRoot() / "larger.json";
  std::ofstream(suite) << R"({"name": "smoke-larger", "seed": 0, "runs": 2, "algorithms": ["nsga2"],
                             "experiment": {"population": 8, "evaluations": 48, "test_seeds": 4}})";
  const CommandResult made =
      RunCommand(Tool("experiment --suite " + suite.string() + " --local-workers 2 --out " + larger.string()));
  EXPECT_EQ(made.exit_code, 0) << made.err;
  return larger;
}

nlohmann::json RunSummary(const fs::path& run) { return nlohmann::json::parse(ReadText(run / "summary.json")); }

TEST_F(ReportCliTest, BudgetComparisonHoldsBothBudgetsRecomputedFromTheRuns) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  const fs::path larger = LargerStudy();
  const std::string study = (StudyRoot() / "study").string();
  const CommandResult report = RunCommand(Tool("report " + larger.string() + " --compare-with " + study));
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const auto rows = ReadCsv(larger / "report" / "budget.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(absl::StrJoin(rows[0], ","),
            "algorithm,runs,evaluations,median_hv_test,iqr_hv_test,compared_runs,compared_evaluations,"
            "compared_median_hv_test,compared_iqr_hv_test,ratio_median_hv_test,p_test,mark_test");
  const auto& row = rows[1];
  ASSERT_EQ(row.size(), 12u);
  EXPECT_EQ(row[0], "nsga2");
  std::vector<double> large_hv, small_hv;
  for (int k = 0; k < kRuns; ++k) {
    large_hv.push_back(RunSummary(larger / "runs" / "nsga2" / absl::StrCat("seed-", k))["hv_test"].get<double>());
    small_hv.push_back(Summary("nsga2", k)["hv_test"].get<double>());
  }
  EXPECT_EQ(row[1], absl::StrCat(kRuns));
  EXPECT_EQ(Number(row[2]), RunSummary(larger / "runs" / "nsga2" / "seed-0")["evaluations"].get<double>());
  EXPECT_EQ(Number(row[3]), *metrics::Median(large_hv));
  EXPECT_EQ(Number(row[4]), *metrics::InterquartileRange(large_hv));
  EXPECT_EQ(row[5], absl::StrCat(kRuns));
  EXPECT_EQ(Number(row[6]), Summary("nsga2", 0)["evaluations"].get<double>());
  EXPECT_GT(Number(row[2]), Number(row[6])) << "the larger budget is the study's";
  EXPECT_EQ(Number(row[7]), *metrics::Median(small_hv));
  EXPECT_EQ(Number(row[8]), *metrics::InterquartileRange(small_hv));
  EXPECT_DOUBLE_EQ(Number(row[9]), *metrics::Median(large_hv) / *metrics::Median(small_hv));
  const metrics::RankSumTestResult test = *metrics::WilcoxonRankSumTest(large_hv, small_hv);
  EXPECT_EQ(Number(row[10]), test.p_value);
  if (test.p_value >= 0.05) {
    EXPECT_EQ(row[11], "=");
  } else {
    EXPECT_EQ(row[11], test.statistic > kRuns * kRuns / 2.0 ? "+" : "-");
  }
  // The documents carry the table and say which algorithm was not compared.
  const std::string markdown = ReadText(larger / "report" / "report.md");
  EXPECT_NE(markdown.find("## Budget comparison"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find(absl::StrCat("| NSGA-II | 2 | ", row[2], " |")), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("moead only in " + study), std::string::npos) << markdown;
  // The sentence is made from the numbers: budgets, the ratio and both medians.
  EXPECT_NE(markdown.find(absl::StrCat("With ", row[2], " evaluations per run against ", row[6])), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find(absl::StrFormat("NSGA-II (%.3gx: %.4g vs %.4g, p = %.3g)", Number(row[9]), Number(row[3]),
                                          Number(row[7]), Number(row[10]))),
            std::string::npos)
      << markdown;
  EXPECT_NE(ReadText(larger / "report" / "tables.tex").find("\\label{tab:budget}"), std::string::npos);
  const std::string html = ReadText(larger / "report" / "report.html");
  EXPECT_NE(html.find("<h2>Budget comparison</h2>"), std::string::npos);
  ExpectRealPng(larger / "report" / "budget_hv_test.png");
  EXPECT_EQ(InlinedImages(html), 8u) << "the seven figures and the budget plot";
}

// A copy of the larger study whose run seed-0 claims another `key` of its
// config is refused with `what` (given the changed run), and gets no report.
void ExpectRefused(const std::string& name, const std::string& key, const nlohmann::json& value,
                   const std::function<std::string(const fs::path&)>& what) {
  const std::string study = (StudyRoot() / "study").string();
  const fs::path copy = StudyRoot() / name;
  fs::remove_all(copy);
  fs::copy(LargerStudy(), copy, fs::copy_options::recursive);
  fs::remove_all(copy / "report");
  const fs::path run = copy / "runs" / "nsga2" / "seed-0";
  nlohmann::json summary = RunSummary(run);
  summary["config"][nlohmann::json::json_pointer(key)] = value;
  std::ofstream(run / "summary.json") << summary.dump();
  const CommandResult report = RunCommand(Tool("report " + copy.string() + " --compare-with " + study));
  EXPECT_EQ(report.exit_code, 2) << report.err;
  const size_t at = report.err.find("neuroaction report:");
  ASSERT_NE(at, std::string::npos) << report.err;
  EXPECT_EQ(report.err.substr(at), absl::StrCat("neuroaction report: cannot compare ", copy.string(), " with ", study,
                                                ": their problems differ: ", run.string(), " has ", what(run), "\n"));
  EXPECT_FALSE(fs::exists(copy / "report")) << name;
}

coordinator::report::RunProblem StoredProblem(const fs::path& run) {
  return *coordinator::report::LoadRunProblem(*coordinator::report::LoadRun(run.string()));
}

TEST_F(ReportCliTest, BudgetComparisonRefusesAnotherProblemAndWritesNothing) {
  ASSERT_EQ(report_->exit_code, 0) << report_->err;
  const fs::path smoke_run = StudyRoot() / "study" / "runs" / "nsga2" / "seed-0";
  const std::string smoke_hash = problem::ProblemSpecHash(StoredProblem(smoke_run).spec);
  ExpectRefused("other-env", "/env_config/vehicles_count", 40, [&](const fs::path& run) {
    const std::string hash = problem::ProblemSpecHash(StoredProblem(run).spec);
    EXPECT_NE(hash, smoke_hash);
    return absl::StrCat("problem ", hash, " but ", smoke_run.string(), " has ", smoke_hash,
                        " (the env, policy architecture, objective scaling or action mode differ)");
  });
  const fs::path absent = StudyRoot() / "absent";
  const CommandResult missing =
      RunCommand(Tool("report " + LargerStudy().string() + " --compare-with " + absent.string()));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("neuroaction report: --compare-with: study directory '" + absent.string() +
                             "' does not exist\n"),
            std::string::npos)
      << missing.err;
  const std::vector<uint64_t> smoke_seeds = StoredProblem(smoke_run).test_seeds;
  ASSERT_EQ(smoke_seeds.size(), kTestSeeds);
  ExpectRefused("other-test-seeds", "/test_seeds", 5, [&](const fs::path& run) {
    const std::vector<uint64_t> seeds = StoredProblem(run).test_seeds;
    return absl::StrCat(seeds.size(), " test seeds from ", seeds.front(), " but ", smoke_run.string(), " has ",
                        kTestSeeds, " test seeds from ", smoke_seeds.front());
  });
}

}  // namespace
}  // namespace neuroaction
