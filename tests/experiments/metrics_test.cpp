#include "experiments/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "util/error.h"

namespace grasptune {
namespace {

Prediction P(const std::string& cls, double view, double truth0, double est0, const std::string& sel_cls,
             double sel_view) {
  Prediction p;
  p.true_class = cls;
  p.true_view = view;
  p.selected_class = sel_cls;
  p.selected_view = sel_view;
  p.truth[0] = truth0;
  p.estimate[0] = est0;
  return p;
}

// Hand-computed: truths 0, 2, 4 (mean 2, spread 4+0+4 = 8); errors 1, 0, 3
// (squared 1+0+9 = 10) -> RMS 10/8; E_NORM mean 4/3, E[e^2] = 10/3,
// std = sqrt(10/3 - 16/9) = sqrt(14/9); one of three frames wrongly selected.
TEST(Metrics, KnownAnswer) {
  std::vector<Prediction> set = {P("PG", 0, 0, 1, "PG", 0), P("PG", 0, 2, 2, "PG", 0),
                                 P("PG", 0, 4, 1, "WH", 0)};
  GroupMetrics m = ComputeGroupMetrics(set, true);
  EXPECT_EQ(m.frames, 3);
  EXPECT_NEAR(m.rms, 10.0 / 8.0, 1e-12);
  EXPECT_NEAR(m.enorm_mean, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.enorm_std, std::sqrt(14.0 / 9.0), 1e-12);
  ASSERT_TRUE(m.esel_pct.has_value());
  EXPECT_NEAR(*m.esel_pct, 100.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.joint_rmse[0], std::sqrt(10.0 / 3.0), 1e-12);
  EXPECT_EQ(m.joint_rmse[1], 0);
  EXPECT_FALSE(ComputeGroupMetrics(set, false).esel_pct.has_value());
}

TEST(Metrics, EnormUsesAllJointsAndPredictingTheMeanGivesRmsOne) {
  std::vector<Prediction> set(2);
  for (auto& p : set) p.true_class = p.selected_class = "WH";
  set[0].truth.setConstant(1);
  set[1].truth.setConstant(3);
  for (auto& p : set) p.estimate.setConstant(2);  // the mean pose
  GroupMetrics m = ComputeGroupMetrics(set, true);
  EXPECT_NEAR(m.rms, 1.0, 1e-12);
  EXPECT_NEAR(m.enorm_mean, 4.0, 1e-12);  // sqrt(16 * 1^2)
  EXPECT_NEAR(m.enorm_std, 0.0, 1e-12);
  EXPECT_EQ(*m.esel_pct, 0.0);
}

TEST(Metrics, GroupsByClassThenViewAndConfusion) {
  std::vector<Prediction> all = {P("WH", 20, 0, 0, "WH", 20), P("PG", -20, 0, 0, "PG", 0),
                                 P("WH", -20, 1, 0, "WH", -20), P("PG", -20, 1, 1, "PG", -20),
                                 P("WH", 20, 1, 1, "PG", -20)};
  auto rows = ComputeMetrics(all, [](const std::string& c, double v) { return !(c == "PG" && v == -20); });
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].grasp_class, "WH");
  EXPECT_EQ(rows[0].view, -20);
  EXPECT_EQ(rows[1].view, 20);
  EXPECT_EQ(rows[1].frames, 2);
  EXPECT_NEAR(*rows[1].esel_pct, 50.0, 1e-12);
  EXPECT_EQ(rows[2].grasp_class, "PG");
  EXPECT_FALSE(rows[2].esel_pct.has_value());

  ConfusionMatrix c = SelectionConfusion(all);
  ASSERT_EQ(c.true_labels.size(), 3u);
  EXPECT_EQ(c.true_labels[0], "WH@-20");
  int total = 0;
  for (auto& r : c.counts)
    for (int v : r) total += v;
  EXPECT_EQ(total, 5);
  auto col = std::find(c.selected_labels.begin(), c.selected_labels.end(), "PG@-20") - c.selected_labels.begin();
  EXPECT_EQ(c.counts[1][col], 1);  // WH@20 once taken for PG@-20
  EXPECT_EQ(c.counts[2][col], 1);
}

// Absolute errors 1, 0, 3 on angle 0 and, in the second frame, 2 on angle 5
// and -4 on angle 9: (1 + 0 + 3 + 2 + 4) / (3 frames * 16 angles).
TEST(Metrics, MeanAbsoluteErrorInDegreesOverEveryAngle) {
  std::vector<Prediction> set = {P("PG", 0, 0, 1, "PG", 0), P("PG", 0, 2, 2, "PG", 0),
                                 P("PG", 0, 4, 1, "WH", 0)};
  set[1].estimate[5] = 2;
  set[1].truth[9] = 4;
  EXPECT_NEAR(ComputeGroupMetrics(set, true).mae_deg, 10.0 / 48.0, 1e-12);
}

// Action 0: PG, PG, WH selected (majority PG: right); action 1: PG, WH (a
// tie: wrong); action 2: WH (wrong). One of three actions right.
TEST(Metrics, PerActionClassAccuracyByMajority) {
  std::vector<Prediction> set;
  const std::pair<int, const char*> frames[] = {{0, "PG"}, {0, "PG"}, {0, "WH"}, {1, "PG"}, {1, "WH"}, {2, "WH"}};
  for (const auto& [action, selected] : frames) {
    set.push_back(P("PG", 0, 0, 0, selected, 0));
    set.back().action = action;
  }
  GroupMetrics m = ComputeGroupMetrics(set, true);
  ASSERT_TRUE(m.action_class_pct.has_value());
  EXPECT_NEAR(*m.action_class_pct, 100.0 / 3.0, 1e-12);
  // A method that selects no module has no such figure.
  for (auto& p : set) p.selected_class.clear();
  EXPECT_FALSE(ComputeGroupMetrics(set, false).action_class_pct.has_value());
}

TEST(Metrics, EmptySetIsAnError) { EXPECT_THROW(ComputeGroupMetrics({}, true), Error); }

}  // namespace
}  // namespace grasptune
