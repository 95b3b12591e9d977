#include "coordinator/report/result_tables.h"

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/io/file.h"
#include "coordinator/report/paper_results.h"
#include "coordinator/report/study_directory.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace neuroaction::coordinator::report {
namespace {

namespace fs = std::filesystem;

class StudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            absl::StrCat("neuroaction_report_tables_", ::testing::UnitTest::GetInstance()->current_test_info()->name(),
                         "_", ::getpid());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A summary.json with only what the tables read.
  void WriteRun(const std::string& parent, const std::string& group, const std::string& algorithm, int k,
                double hv_train, double hv_test, int episodes = 2000) {
    const fs::path dir = root_ / parent / group / absl::StrCat("seed-", k);
    fs::create_directories(dir);
    const nlohmann::json summary = {
        {"algorithm", algorithm}, {"seed", k}, {"evaluations", 1000}, {"training_episodes", episodes},
        {"reference_point", {0, 0, 1}}, {"hv_train", hv_train}, {"hv_test", hv_test},
        {"front_train", {{-20, -10, 0.1}}}, {"front_test", {{-19, -9, 0.2}}}, {"config", nlohmann::json::object()}};
    ASSERT_TRUE(io::WriteFile((dir / "summary.json").string(), summary.dump()).ok());
  }

  void WriteGroup(const std::string& group, const std::vector<double>& train, const std::vector<double>& test) {
    for (size_t k = 0; k < train.size(); ++k) WriteRun("runs", group, group, static_cast<int>(k), train[k], test[k]);
  }

  fs::path root_;
};

TEST_F(StudyTest, Table1MediansIqrsPValuesAndMarks) {
  WriteGroup("nsga2", {10, 11, 12, 13, 14, 15}, {1, 2, 3, 4, 5, 6});
  WriteGroup("moead", {1, 2, 3, 4, 5, 6}, {10, 11, 12, 13, 14, 15});
  WriteGroup("hype", {9.5, 10.5, 11.5, 12.5, 13.5, 14.5}, {3.5, 4.5, 5.5, 6.5, 7.5, 8.5});
  const absl::StatusOr<Study> study = LoadStudy(root_.string());
  ASSERT_TRUE(study.ok()) << study.status();
  const absl::StatusOr<std::vector<Table1Row>> rows = ComputeTable1(*study);
  ASSERT_TRUE(rows.ok()) << rows.status();
  ASSERT_EQ(rows->size(), 3u);
  // Directories in name order: hype, moead, nsga2.
  const Table1Row& hype = (*rows)[0];
  const Table1Row& moead = (*rows)[1];
  const Table1Row& nsga2 = (*rows)[2];
  EXPECT_EQ(nsga2.display, "NSGA-II");
  EXPECT_EQ(nsga2.runs, 6);
  // R: median(10:15) = 12.5, IQR(10:15) = 13.75 - 11.25.
  EXPECT_EQ(nsga2.train.median, 12.5);
  EXPECT_EQ(nsga2.train.iqr, 2.5);
  EXPECT_EQ(nsga2.train.mark, "best");
  // R: wilcox.test(1:6, 10:15)$p.value = 2 / choose(12, 6) = 0.002164502.
  EXPECT_NEAR(moead.train.p, 2.0 / 924.0, 1e-15);
  EXPECT_EQ(moead.train.mark, "-");
  EXPECT_GE(hype.train.p, 0.05);
  EXPECT_EQ(hype.train.mark, "=");
  // On the test seeds MOEA/D is best and NSGA-II significantly worse.
  EXPECT_EQ(moead.test.mark, "best");
  EXPECT_EQ(nsga2.test.mark, "-");

  const std::string csv = Table1Csv(*rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kTable1Header);
  EXPECT_NE(csv.find("\nnsga2,6,12.5,2.5,,best,3.5,2.5,"), std::string::npos) << csv;

  const std::vector<std::string> notes = CompareTable1WithPaper(*rows);
  ASSERT_GE(notes.size(), 2u);
  // Training: NSGA-II > HypE > MOEA/D, as in the paper.
  EXPECT_EQ(notes[0], "On training seeds our ordering by median HV, NSGA-II > HypE > MOEA/D, is the paper's.");
  // Test: MOEA/D > HypE > NSGA-II, the reverse.
  bool found = false;
  for (const std::string& note : notes) {
    if (note.rfind("On held-out test seeds our ordering by median HV differs from the paper's: ours is MOEA/D > HypE "
                   "> NSGA-II, the paper's NSGA-II > HypE > MOEA/D (MOEA/D is 1st here and 3rd in the paper; NSGA-II "
                   "is 3rd here and 1st in the paper).",
                   0) == 0) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << ::testing::PrintToString(notes);
}

TEST_F(StudyTest, Table2CoefficientOfVariationIsIqrOverMedianAndEpisodesAreRecorded) {
  WriteGroup("nsga2", {10, 11, 12, 13, 14, 15}, {1, 2, 3, 4, 5, 6});
  for (int k = 0; k < 6; ++k) WriteRun("baseline", "morl-pg", "morl-pg", k, 4 + k, 2 + k, 2000);
  const absl::StatusOr<Study> study = LoadStudy(root_.string());
  ASSERT_TRUE(study.ok()) << study.status();
  const absl::StatusOr<std::vector<Table2Row>> rows = ComputeTable2(*study);
  ASSERT_TRUE(rows.ok()) << rows.status();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].method, "nsga2");
  EXPECT_EQ((*rows)[0].cv_train, 2.5 / 12.5);
  EXPECT_EQ((*rows)[1].method, "morl-pg");
  EXPECT_EQ((*rows)[1].display, "MORL-PG");
  EXPECT_EQ((*rows)[1].median_train, 6.5);
  EXPECT_EQ((*rows)[1].episodes, 2000);
  const std::string csv = Table2Csv(*rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kTable2Header);
  const std::vector<std::string> notes = CompareTable2WithPaper(*rows);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0].rfind("On training seeds NSGA-II's median HV (12.5) is above MORL-PG's (6.5), as in the paper", 0),
            0u)
      << notes[0];
}

TEST_F(StudyTest, MissingAndIncompleteRunsAreNamed) {
  WriteGroup("nsga2", {10, 11}, {1, 2});
  fs::create_directories(root_ / "runs" / "moead" / "seed-0");  // started, never finished
  ASSERT_TRUE(io::WriteFile((root_ / "suite.json").string(),
                            R"({"runs": 2, "algorithms": ["nsga2", {"name": "moead", "algorithm": "moead"}]})")
                  .ok());
  const absl::StatusOr<Study> study = LoadStudy(root_.string());
  ASSERT_FALSE(study.ok());
  EXPECT_EQ(study.status().code(), absl::StatusCode::kFailedPrecondition);
  const std::string message(study.status().message());
  EXPECT_NE(message.find("2 run(s)"), std::string::npos) << message;
  EXPECT_NE(message.find((root_ / "runs" / "moead" / "seed-0").string() + "' is incomplete: no summary.json"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find((root_ / "runs" / "moead" / "seed-1").string() + "' does not exist"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace neuroaction::coordinator::report
