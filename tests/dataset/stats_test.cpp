#include "dataset/stats.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "util/error.h"
#include "util/json_text.h"
#include "util/linalg.h"

namespace grasptune {
namespace {

// Adds one frame of `cls`/`action` seen from `azimuth` with the given angles.
void Add(Dataset& d, int cls, int action, int frame, float azimuth, const JointAngles& a) {
  d.images.push_back(0);
  for (int k = 0; k < kNumAngles; ++k) d.joints.push_back(float(a[k]));
  d.grasp_class.push_back(cls);
  d.action.push_back(action);
  d.frame.push_back(frame);
  d.view_azimuth_deg.push_back(azimuth);
  d.view_elevation_deg.push_back(0);
}

Dataset Empty() {
  Dataset d;
  d.width = d.height = 1;
  d.class_names = {"PG", "WH"};
  for (const auto& n : AngleNames()) d.joint_names.emplace_back(n);
  return d;
}

// Angle 0 carries a synthetic aperture that peaks at frame `peak`; the final
// posture of each action is `final`.
void AddAction(Dataset& d, int cls, int action, int frames, int peak, const JointAngles& final,
               float azimuth = 0) {
  for (int f = 0; f < frames; ++f) {
    JointAngles a = f == frames - 1 ? final : JointAngles::Zero();
    if (f != frames - 1) a[0] = 100 - std::abs(f - peak);
    Add(d, cls, action, f, azimuth, a);
  }
}

double Aperture(const JointAngles& a) { return a[0]; }

TEST(LeadingVarianceShare, KnownSpectrum) {
  // Independent columns with standard deviations 3, 2, 1 (exactly, by construction).
  Eigen::MatrixXd x(4, 3);
  x << 3, 2, 1, -3, 2, -1, 3, -2, -1, -3, -2, 1;
  // Column variances 12, 16/3, 4/3 over n-1 = 3; columns are orthogonal.
  EXPECT_NEAR(LeadingVarianceShare(x, 1), 9.0 / 14, 1e-12);
  EXPECT_NEAR(LeadingVarianceShare(x, 2), 13.0 / 14, 1e-12);
  EXPECT_NEAR(LeadingVarianceShare(x, 3), 1.0, 1e-12);
}

TEST(LeadingVarianceShare, RotationInvariant) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  Eigen::MatrixXd x(50, 16);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 16; ++j) x(i, j) = g(rng) * (j < 2 ? 10 : 1);
  Eigen::MatrixXd q = Eigen::MatrixXd::NullaryExpr(16, 16, [&] { return g(rng); });
  q = OrthonormalColumns(q);
  EXPECT_NEAR(LeadingVarianceShare(x, 2), LeadingVarianceShare(x * q, 2), 1e-9);
  EXPECT_GT(LeadingVarianceShare(x, 2), 0.8);
}

TEST(LeadingVarianceShare, ConstantSamplesGiveOne) {
  EXPECT_EQ(LeadingVarianceShare(Eigen::MatrixXd::Ones(5, 16), 2), 1.0);
}

TEST(DatasetStats, SynergiesAndPeakTiming) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  Dataset d = Empty();
  // PG: final postures on a 2-D plane (share ~1); WH: isotropic (share ~2/16).
  for (int a = 0; a < 30; ++a) {
    JointAngles plane = JointAngles::Zero();
    const double u = g(rng), v = g(rng);
    for (int k = 0; k < kNumAngles; ++k) plane[k] = 20 * u * (k % 2) + 10 * v * (k % 3 == 0);
    AddAction(d, 0, a, 11, 7, plane);
    JointAngles iso = JointAngles::NullaryExpr([&] { return g(rng); });
    AddAction(d, 1, a, 11, a % 2 ? 6 : 8, iso);
  }
  const DatasetStats s = ComputeDatasetStats(d, Aperture);
  ASSERT_EQ(s.classes.size(), 2u);
  EXPECT_EQ(s.classes[0].name, "PG");
  EXPECT_EQ(s.classes[0].actions, 30);
  EXPECT_GT(s.classes[0].pc12_share, 0.999);
  EXPECT_LT(s.classes[1].pc12_share, 0.4);
  EXPECT_NEAR(s.classes[0].peak_mean, 0.7, 1e-12);
  EXPECT_NEAR(s.classes[0].peak_min, 0.7, 1e-12);
  EXPECT_NEAR(s.classes[1].peak_mean, 0.7, 1e-12);
  EXPECT_NEAR(s.classes[1].peak_min, 0.6, 1e-12);
  EXPECT_NEAR(s.classes[1].peak_max, 0.8, 1e-12);
  EXPECT_NEAR(s.classes[0].peak_aperture_mm_mean, 100, 1e-9);
  EXPECT_EQ(s.overall.actions, 60);
  EXPECT_NEAR(s.overall.peak_mean, 0.7, 1e-12);
  auto j = ParseJson(s.ToJson());
  EXPECT_EQ(j["overall"]["actions"].get<int>(), 60);
  EXPECT_EQ(j["classes"][1]["name"].get<std::string>(), "WH");
  EXPECT_NE(s.Table().find("PG"), std::string::npos);
}

TEST(DatasetStats, EachActionCountsOnceWhateverTheViews) {
  Dataset d = Empty();
  JointAngles fin = JointAngles::Constant(5);
  for (int a = 0; a < 3; ++a) {
    AddAction(d, 0, a, 6, 3, fin, -80);
    AddAction(d, 0, a, 6, 3, fin, 80);
  }
  const DatasetStats s = ComputeDatasetStats(d, Aperture);
  ASSERT_EQ(s.classes.size(), 1u);
  EXPECT_EQ(s.classes[0].actions, 3);
  EXPECT_NEAR(s.classes[0].peak_mean, 0.6, 1e-12);
}

TEST(DatasetStats, EmptyDatasetIsAnError) {
  EXPECT_THROW(ComputeDatasetStats(Empty(), Aperture), Error);
}

}  // namespace
}  // namespace grasptune
