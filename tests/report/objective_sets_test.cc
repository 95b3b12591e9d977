// Every objective set end to end: a short run under it gives a consistent
// front (the set's columns, mutually non-dominated, feasible where the set
// constrains, HVs recomputable from the stored vectors, test columns equal
// to an independent re-evaluation), and the stored run reads back, selects
// and reports like a paper run.
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/io/file.h"
#include "common/metrics/pareto.h"
#include "common/problem/local/local_evaluator.h"
#include "common/problem/local/policy_evaluation.h"
#include "common/problem/objective_set.h"
#include "coordinator/experiment_config.h"
#include "coordinator/experiment_output.h"
#include "coordinator/experiment_run.h"
#include "coordinator/front.h"
#include "coordinator/report/front_selection.h"
#include "coordinator/report/run_directory.h"
#include "coordinator/report/study_report.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

namespace fs = std::filesystem;

ExperimentSettings Settings(const std::string& json) {
  return ResolveExperimentConfig(ParseExperimentConfig(json, "test").value()).value();
}

Eigen::MatrixXd Rows(const std::vector<FrontPolicy>& front, bool test, Eigen::Index columns) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(front.size()), columns);
  for (size_t i = 0; i < front.size(); ++i) {
    const Eigen::VectorXd& v = test ? front[i].test_objectives : front[i].train_objectives;
    rows.row(static_cast<Eigen::Index>(i)) = v.head(columns).transpose();
  }
  return rows;
}

TEST(ObjectiveSetConfig, NamesReferencePointsAndErrors) {
  EXPECT_EQ(Settings("{}").reference_point, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(Settings(R"({"objective_set": "collision-constraint"})").reference_point, Eigen::Vector2d(0, 0));
  EXPECT_EQ(Settings(R"({"objective_set": "lane-changes"})").reference_point, Eigen::Vector4d(0, 0, 1, 40));
  EXPECT_EQ(problem::ColumnNamesOf(problem::ObjectiveSet::kCollisionConstraint),
            (std::vector<std::string>{"speed", "right_lane", "collision"}));
  absl::StatusOr<ExperimentSettings> bad =
      ResolveExperimentConfig(ParseExperimentConfig(R"({"objective_set": "comfort"})", "test").value());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("objective_set"), std::string::npos) << bad.status();
  absl::StatusOr<ExperimentSettings> short_reference = ResolveExperimentConfig(
      ParseExperimentConfig(R"({"objective_set": "lane-changes", "reference_point": [0, 0, 1]})", "test").value());
  ASSERT_FALSE(short_reference.ok());
  EXPECT_NE(short_reference.status().message().find("4 values (speed, right_lane, collision, lane_changes)"),
            std::string::npos)
      << short_reference.status();
  // The paper's resolved config does not name the set, so stored paper runs stay valid.
  EXPECT_FALSE(ResolvedConfig(Settings("{}")).value().has_objective_set());
}

struct SetCase {
  const char* set;
  const char* algorithm;
  int objectives;
  int columns;
};

class ObjectiveSetRun : public ::testing::TestWithParam<SetCase> {};

TEST_P(ObjectiveSetRun, FrontIsConsistentAndTheReportReadsIt) {
  const SetCase& c = GetParam();
  const ExperimentSettings settings =
      Settings(absl::StrCat(R"({"objective_set": ")", c.set, R"(", "algorithm": ")", c.algorithm,
                            R"(", "population": 20, "evaluations": 80, "seed": 3, "test_seeds": 6})"));
  ASSERT_EQ(settings.reference_point.size(), c.objectives);
  std::unique_ptr<problem::LocalEvaluator> evaluator = problem::LocalEvaluator::Create(settings.problem, 2).value();
  absl::StatusOr<ExperimentResult> result = RunExperiment(settings, *evaluator);
  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_FALSE(result->front.empty());

  const bool constrained = c.columns > c.objectives;
  const Eigen::MatrixXd train = Rows(result->front, false, c.columns);
  const Eigen::MatrixXd test = Rows(result->front, true, c.columns);
  const Eigen::MatrixXd train_objectives = train.leftCols(c.objectives);
  // Mutually non-dominated on the minimised objectives.
  EXPECT_EQ(metrics::NonDominatedIndices(train_objectives).value().size(), result->front.size());
  Front feasible_train{.rows = {}, .decisions = {}, .objectives = train_objectives, .violations = {}};
  Front tested{.rows = {}, .decisions = {}, .objectives = test.leftCols(c.objectives), .violations = {}};
  if (constrained) {
    feasible_train.violations = train.col(c.columns - 1);
    tested.violations = test.col(c.columns - 1);
    // Constrained domination: when any member is feasible, all are.
    if ((train.col(c.columns - 1).array() == 0).any()) {
      EXPECT_TRUE((train.col(c.columns - 1).array() == 0).all());
    }
  }
  EXPECT_EQ(result->hv_train, FeasibleFrontHypervolume(feasible_train, settings.reference_point).value());
  EXPECT_EQ(result->hv_test, FeasibleFrontHypervolume(tested, settings.reference_point).value());

  // The test columns of member 0, recomputed from its episodes.
  const Eigen::VectorXd& decision = result->front[0].decision;
  problem::PolicyEvaluation again =
      problem::EvaluatePolicy(settings.problem, std::span<const double>(decision.data(), decision.size()),
                              result->test_seeds)
          .value();
  EXPECT_EQ(test.row(0).head<3>().transpose(), again.objectives);
  if (c.columns == 4) {
    double lane_changes = 0;
    for (const problem::EpisodeOutcome& episode : again.episodes) {
      EXPECT_LE(episode.lane_changes, episode.steps);
      lane_changes += episode.lane_changes;
    }
    EXPECT_EQ(test(0, 3), lane_changes / static_cast<double>(again.episodes.size()));
  }

  // Stored, read back, selected from and reported on.
  const fs::path study = fs::temp_directory_path() / absl::StrCat("neuroaction_objective_sets_", ::getpid(), "_", c.set, "_", c.algorithm);
  fs::remove_all(study);
  const fs::path run_dir = study / "runs" / c.algorithm / "seed-0";
  ASSERT_TRUE(WriteExperimentOutput(settings, *result, run_dir.string()).ok());
  absl::StatusOr<report::StoredRun> stored = report::LoadRun(run_dir.string());
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->objective_names, problem::ColumnNamesOf(settings.objective_set));
  EXPECT_EQ(stored->front_train, train);
  EXPECT_EQ(stored->front_test, test);
  EXPECT_EQ(stored->reference_point, settings.reference_point);
  absl::StatusOr<int> knee = report::SelectPolicy(stored->front_test, report::SelectionRule{});
  ASSERT_TRUE(knee.ok()) << knee.status();
  EXPECT_LT(*knee, static_cast<int>(result->front.size()));
  if (c.columns == 4) {
    report::SelectionRule calm{report::SelectionRule::Kind::kPrefer, report::ParsePreference("lane_changes=1").value(),
                               {}};
    const int id = report::SelectPolicy(stored->front_train, calm).value();
    EXPECT_EQ(stored->front_train(id, 3), stored->front_train.col(3).minCoeff());
  } else {
    report::SelectionRule four{report::SelectionRule::Kind::kPrefer, report::ParsePreference("lane_changes=1").value(),
                               {}};
    EXPECT_FALSE(report::SelectPolicy(stored->front_train, four).ok());
  }
  absl::Status report = report::WriteStudyReport(study.string());
  ASSERT_TRUE(report.ok()) << report;
  const std::string table1 = io::ReadFile((study / "report" / "table1.csv").string()).value();
  EXPECT_NE(table1.find(absl::StrCat("\n", c.algorithm, ",1,")), std::string::npos) << table1;
  EXPECT_GT(fs::file_size(study / "report" / "fronts_3d.png"), 1000u);
  fs::remove_all(study);
}

INSTANTIATE_TEST_SUITE_P(Sets, ObjectiveSetRun,
                         ::testing::Values(SetCase{"paper", "nsga2", 3, 3},
                                           SetCase{"collision-constraint", "nsga2", 2, 3},
                                           SetCase{"lane-changes", "nsga3", 4, 4},
                                           SetCase{"lane-changes", "moeadd", 4, 4}),
                         [](const ::testing::TestParamInfo<SetCase>& info) {
                           std::string name = absl::StrCat(info.param.set, "_", info.param.algorithm);
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace neuroaction::coordinator
