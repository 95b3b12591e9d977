#include "coordinator/report/front_selection.h"

#include "gtest/gtest.h"

namespace neuroaction::coordinator::report {
namespace {

// Rows: (speed, right_lane, collision), minimised. Rows 3 and 4 are dominated by row 1.
Eigen::MatrixXd Front() {
  Eigen::MatrixXd front(5, 3);
  front << -30, -2, 0.5,  // 0: fastest, crashes half the time
      -29, -28, 0.05,     // 1: the compromise (knee)
      -20, -30, 0.0,      // 2: most right-lane-loyal, never crashes
      -24, -9, 0.2,       // 3
      -28, -5, 0.3;       // 4
  return front;
}

SelectionRule Prefer(double speed, double right_lane) {
  SelectionRule rule;
  rule.kind = SelectionRule::Kind::kPrefer;
  rule.weights = Eigen::Vector3d(speed, right_lane, 0);
  return rule;
}

TEST(SelectPolicyTest, PreferenceForOneObjectivePicksItsBestMember) {
  EXPECT_EQ(*SelectPolicy(Front(), Prefer(1, 0)), 0);
  EXPECT_EQ(*SelectPolicy(Front(), Prefer(0, 1)), 2);
}

TEST(SelectPolicyTest, WeightedSumOfNormalisedObjectives) {
  // Over the non-dominated rows 0, 1, 2: speed (f + 30) / 10 = 0, 0.1, 1; right_lane (f + 30) / 28 = 1, 1/14, 0.
  // 0.7 / 0.3: 0.3, 0.0914, 0.7 -> row 1; 0.95 / 0.05: 0.05, 0.0986, 0.95 -> row 0.
  EXPECT_EQ(*SelectPolicy(Front(), Prefer(0.7, 0.3)), 1);
  EXPECT_EQ(*SelectPolicy(Front(), Prefer(0.95, 0.05)), 0);
  // Weights need not sum to 1: only their ratio matters.
  EXPECT_EQ(*SelectPolicy(Front(), Prefer(19, 1)), 0);
}

TEST(SelectPolicyTest, MaximaFilterBeforeChoosing) {
  SelectionRule rule = Prefer(1, 0);
  rule.maxima = {{2, 0.1}};
  EXPECT_EQ(*SelectPolicy(Front(), rule), 1);
  rule.maxima = {{2, 0.0}};
  EXPECT_EQ(*SelectPolicy(Front(), rule), 2);
  rule.maxima = {{2, 0.0}, {0, -25}};
  const absl::StatusOr<int> none = SelectPolicy(Front(), rule);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(none.status().message().find("collision <= 0"), absl::string_view::npos) << none.status();
}

TEST(SelectPolicyTest, KneeIsTheCompromiseAndNeverADominatedMember) {
  EXPECT_EQ(*SelectPolicy(Front(), SelectionRule{}), 1);
  // Without row 1 the dominated rows 3 and 4 come back as candidates.
  Eigen::MatrixXd front = Front();
  front.row(1) << 0, 0, 1;  // the worst point, now dominated by everything
  const int knee = *SelectPolicy(front, SelectionRule{});
  EXPECT_NE(knee, 1);
}

TEST(ParseSelectionTest, PreferenceAndMaximaSyntax) {
  EXPECT_EQ(*ParsePreference("speed=0.7,right_lane=0.3"), Eigen::Vector4d(0.7, 0.3, 0, 0));
  EXPECT_EQ(ParsePreference("speed=0.7,lane=0.3").status().message(),
            "--prefer: 'lane=0.3' is not OBJECTIVE=NUMBER with OBJECTIVE one of speed, right_lane, collision, lane_changes");
  EXPECT_EQ(ParsePreference("speed=-1").status().message(), "--prefer: the weight of speed is -1, expected >= 0");
  EXPECT_EQ(ParsePreference("speed=0").status().message(), "--prefer: every weight is 0, expected one above 0");
  EXPECT_EQ(ParsePreference("speed=1,speed=2").status().message(), "--prefer: speed is given twice");
  EXPECT_EQ(ParseMaxima("collision=x").status().message(), "--max: 'x' in 'collision=x' is not a finite number");
  const auto maxima = *ParseMaxima("collision=0,speed=-20");
  ASSERT_EQ(maxima.size(), 2u);
  EXPECT_EQ(maxima[0], std::make_pair(2, 0.0));
  EXPECT_EQ(maxima[1], std::make_pair(0, -20.0));
}

}  // namespace
}  // namespace neuroaction::coordinator::report
