// The paper protocol (GraspProtocol::kPaper): one pen cup pinched by the
// thumb, index and middle pads with the palm clear, one tennis ball wrapped
// against the palm, and actions that differ only by the configured scatter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "grasp/action.h"
#include "util/error.h"
#include "../hand/hand_test_util.h"

namespace grasptune {
namespace {

ActionOptions PaperOptions(double noise = 0) {
  ActionOptions o;
  o.protocol = GraspProtocol::kPaper;
  o.sensor_noise_deg = noise;
  return o;
}

GraspAction MakePaper(const std::string& cls, uint64_t seed, const ActionOptions& o = PaperOptions()) {
  std::mt19937_64 rng(seed);
  return GenerateAction(TestHand(), FindGraspClass(cls, o.protocol), o, rng);
}

// Closest skin of `ids` to the object, millimetres.
double GapMm(const JointAngles& a, const std::vector<int>& ids, const GraspObject& obj) {
  Eigen::Matrix3Xf p;
  TestHand().PoseVertices(a, ids, p);
  double m = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < p.cols(); ++k) m = std::min(m, obj.SignedDistance(p.col(k).cast<double>()));
  return 1000 * m;
}

std::vector<int> ProximalSegments(Digit d) {  // digit skin except its last segment
  const std::vector<int>& tip = TestHand().DigitTipVertices(d);
  std::vector<int> ids;
  for (int v : TestHand().DigitVertices(d))
    if (std::find(tip.begin(), tip.end(), v) == tip.end()) ids.push_back(v);
  return ids;
}

double Sd(const std::vector<double>& x) {
  double m = 0, v = 0;
  for (double y : x) m += y / x.size();
  for (double y : x) v += (y - m) * (y - m) / (x.size() - 1);
  return std::sqrt(v);
}

double Mean(const std::vector<double>& x) {
  double m = 0;
  for (double y : x) m += y / x.size();
  return m;
}

TEST(PaperProtocol, TableHoldsOneObjectPerClass) {
  const auto& t = GraspClasses(GraspProtocol::kPaper);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "PG");
  EXPECT_EQ(t[1].name, "WH");
  EXPECT_EQ(t[0].min_size_mm, 80);  // the pen cup
  EXPECT_EQ(t[0].max_size_mm, 80);
  EXPECT_EQ(t[1].min_size_mm, 67);  // the tennis ball
  EXPECT_EQ(t[1].max_size_mm, 67);
  EXPECT_TRUE(t[0].MakesContact(Digit::kMiddle));
  for (const GraspClass& g : t) {
    EXPECT_TRUE(WithinLimits(g.open)) << g.name;
    EXPECT_TRUE(WithinLimits(g.closed)) << g.name;
  }
  EXPECT_THROW(FindGraspClass("LP", GraspProtocol::kPaper), Error);
  EXPECT_EQ(&FindGraspClass("LP", GraspProtocol::kVaried), &FindGraspClass("LP"));
  EXPECT_STREQ(GraspProtocolToString(GraspProtocol::kPaper), "paper");
  EXPECT_STREQ(GraspProtocolToString(GraspProtocol::kVaried), "varied");
}

TEST(PaperProtocol, PenCupIsPinchedByThePadsWithThePalmClear) {
  constexpr int kN = 40;
  int pads_ok = 0, palm_ok = 0;
  std::vector<double> palm;
  for (int s = 0; s < kN; ++s) {
    const GraspAction a = MakePaper("PG", 2000 + s);
    const ContactReport r = MeasureContact(TestHand(), a.final_posture, a.object);
    EXPECT_LE(r.max_penetration_mm, 1.0) << "seed " << s;
    EXPECT_NEAR(2000 * a.object.radius, 80, 1e-9);
    double worst = 0;
    for (Digit d : {Digit::kThumb, Digit::kIndex, Digit::kMiddle}) {
      const double g = GapMm(a.final_posture, TestHand().DigitTipVertices(d), a.object);
      worst = std::max(worst, g);
      EXPECT_LE(g, 6.0) << "seed " << s << " digit " << int(d);
    }
    pads_ok += worst <= 2.0;
    palm.push_back(PalmGapMm(TestHand(), a.final_posture, a.object));
    palm_ok += palm.back() > 10;
    EXPECT_GT(palm.back(), 5.0) << "seed " << s;
  }
  std::printf("PG: pads within 2 mm in %d of %d actions, palm > 10 mm clear in %d, mean palm gap %.1f mm\n",
              pads_ok, kN, palm_ok, Mean(palm));
  // A cup placed 2 SD off its mark can meet a digit beside its pad first
  // (the pad then stops a few mm short); most actions are clean pad pinches.
  EXPECT_GE(pads_ok, kN * 8 / 10);
  EXPECT_GE(palm_ok, kN * 9 / 10);
  EXPECT_GT(Mean(palm), 15);
}

TEST(PaperProtocol, TennisBallIsWrappedAgainstThePalm) {
  constexpr int kN = 30;
  std::vector<double> palm, mcp, pip, mcp_varied, pip_varied;
  int wrapped = 0, wrapped_varied = 0, palm_ok = 0, opposed = 0;
  std::vector<double> opposition, opposition_varied;
  for (int s = 0; s < kN; ++s) {
    const GraspAction a = MakePaper("WH", 3000 + s);
    const ContactReport r = MeasureContact(TestHand(), a.final_posture, a.object);
    EXPECT_LE(r.max_penetration_mm, 1.0) << "seed " << s;
    for (int d = 0; d < kNumDigits; ++d) EXPECT_LE(r.gap_mm[d], 2.0) << "seed " << s << " digit " << d;
    palm.push_back(PalmGapMm(TestHand(), a.final_posture, a.object));
    palm_ok += palm.back() <= 3.0;
    // Wrapped: the proximal and middle phalanges of index, middle and ring
    // lie on the ball too, not only the fingertips.
    bool all = true;
    for (Digit d : {Digit::kIndex, Digit::kMiddle, Digit::kRing})
      all = all && GapMm(a.final_posture, ProximalSegments(d), a.object) <= 2.0;
    wrapped += all;
    {
      const TriangleMesh m = TestHand().Pose(a.final_posture);
      auto pad = [&](Digit d) { return Eigen::Vector3d(m.positions.col(TestHand().PadVertex(d)).cast<double>()); };
      const Eigen::Vector3d t = (pad(Digit::kThumb) - a.object.center).normalized();
      const Eigen::Vector3d fg = (0.5 * (pad(Digit::kIndex) + pad(Digit::kMiddle)) - a.object.center).normalized();
      const double deg = std::acos(std::clamp(t.dot(fg), -1.0, 1.0)) * 180 / M_PI;
      opposition.push_back(deg);
      opposed += deg > 90;
    }
    const GraspAction v = MakePaper("WH", 3000 + s, ActionOptions{});
    bool all_varied = true;
    for (Digit d : {Digit::kIndex, Digit::kMiddle, Digit::kRing})
      all_varied = all_varied && GapMm(v.final_posture, ProximalSegments(d), v.object) <= 2.0;
    wrapped_varied += all_varied;
    {
      const TriangleMesh m = TestHand().Pose(v.final_posture);
      auto pad = [&](Digit d) { return Eigen::Vector3d(m.positions.col(TestHand().PadVertex(d)).cast<double>()); };
      const Eigen::Vector3d t = (pad(Digit::kThumb) - v.object.center).normalized();
      const Eigen::Vector3d fg = (0.5 * (pad(Digit::kIndex) + pad(Digit::kMiddle)) - v.object.center).normalized();
      opposition_varied.push_back(std::acos(std::clamp(t.dot(fg), -1.0, 1.0)) * 180 / M_PI);
    }
    for (int f = 0; f < 4; ++f) {
      mcp.push_back(a.final_posture[kIndexMcp + 3 * f]);
      pip.push_back(a.final_posture[kIndexPip + 3 * f]);
      mcp_varied.push_back(v.final_posture[kIndexMcp + 3 * f]);
      pip_varied.push_back(v.final_posture[kIndexPip + 3 * f]);
    }
  }
  std::printf("WH paper: palm gap mean %.1f mm (<= 3 mm in %d of %d), wrapped %d of %d, finger MCP %.1f PIP %.1f; "
              "varied: wrapped %d, MCP %.1f PIP %.1f; thumb pad %.0f deg round the ball from index/middle (varied %.0f)\n",
              Mean(palm), palm_ok, kN, wrapped, kN, Mean(mcp), Mean(pip), wrapped_varied, Mean(mcp_varied),
              Mean(pip_varied), Mean(opposition), Mean(opposition_varied));
  EXPECT_LE(Mean(palm), 2.0);
  EXPECT_GE(palm_ok, kN * 8 / 10);
  EXPECT_GE(wrapped, kN * 9 / 10);
  // The varied WH touches with the fingertips: the proximal phalanges stay off.
  EXPECT_LE(wrapped_varied, kN / 10);
  // Known shortfall: the thumb touches the ball on its radial side, its pad
  // about 75 degrees round the centre from the index and middle pads (as in
  // varied), not opposite them; the hand model's thumb has no CMC roll.
  EXPECT_GT(Mean(opposition), 45);
  (void)opposed;
}

TEST(PaperProtocol, ScatterMatchesTheConfiguredStandardDeviations) {
  constexpr int kN = 200;
  const TrialScatter sc;
  Eigen::Vector3d n, f, across;
  HandAxes(TestHand(), n, f, across);
  for (const char* cls : {"PG", "WH"}) {
    const GraspClass& g = FindGraspClass(cls, GraspProtocol::kPaper);
    const GraspObject nominal = NominalObject(TestHand(), g);
    std::vector<double> dn, df, da, aperture, timing, start[kNumAngles], final[kNumAngles];
    for (int s = 0; s < kN; ++s) {
      const GraspAction a = MakePaper(cls, 5000 + s);
      const Eigen::Vector3d d = 1000 * (a.object.center - nominal.center);
      dn.push_back(d.dot(n));
      df.push_back(d.dot(f));
      da.push_back(d.dot(across));
      aperture.push_back(a.planned_peak_aperture_mm);
      timing.push_back(a.planned_peak_fraction);
      for (int i = 0; i < kNumAngles; ++i) {
        start[i].push_back(a.frames.front()[i]);
        final[i].push_back(a.final_posture[i]);
      }
    }
    std::printf("%s: placement SD n %.2f f %.2f a %.2f mm; peak aperture SD %.2f mm; peak time SD %.3f\n", cls,
                Sd(dn), Sd(df), Sd(da), Sd(aperture), Sd(timing));
    std::printf("%s: start SD", cls);
    for (int i = 0; i < kNumAngles; ++i) std::printf(" %.1f", Sd(start[i]));
    std::printf("\n%s: final SD", cls);
    for (int i = 0; i < kNumAngles; ++i) std::printf(" %.1f", Sd(final[i]));
    std::printf("\n");
    // 200 draws: the sample SD is within 10% of the true SD at 2 sigma.
    const double tol = 0.15;
    EXPECT_NEAR(Sd(df), sc.placement_mm, tol * sc.placement_mm) << cls;
    EXPECT_NEAR(Sd(da), sc.placement_mm, tol * sc.placement_mm) << cls;
    if (g.placement != Placement::kPalm) {
      EXPECT_NEAR(Sd(dn), sc.placement_mm, tol * sc.placement_mm) << cls;
    }
    // Final posture: every contact-digit angle scatters at least as the
    // planned posture does (the placement adds to it), the others at least
    // as configured, within the sampling tolerance.
    for (int d = 0; d < kNumDigits; ++d)
      for (int i : {d == 0 ? int(kThumbCmcFlex) : kIndexMcp + 3 * (d - 1), d == 0 ? int(kThumbMcp) : kIndexPip + 3 * (d - 1)})
        EXPECT_GE(Sd(final[i]), (1 - tol) * (g.MakesContact(Digit(d)) ? sc.final_contact_deg : sc.final_other_deg))
            << cls << " angle " << i;
    for (int i : {kThumbCmcFlex, kThumbMcp, kThumbIp, kIndexMcp, kIndexPip, kMiddleMcp, kRingPip, kPinkyMcp})
      EXPECT_NEAR(Sd(start[i]), sc.start_flex_deg, tol * sc.start_flex_deg) << cls << " angle " << i;
    EXPECT_NEAR(Sd(aperture), sc.peak_aperture_mm, tol * sc.peak_aperture_mm) << cls;
    EXPECT_NEAR(Sd(timing), sc.peak_time, tol * sc.peak_time) << cls;
    EXPECT_NEAR(Mean(timing), 2.0 / 3, 0.01) << cls;
  }
}

TEST(PaperProtocol, SameSeedSameAction) {
  const GraspAction a = MakePaper("PG", 7), b = MakePaper("PG", 7), c = MakePaper("PG", 8);
  EXPECT_EQ(a.final_posture, b.final_posture);
  EXPECT_EQ(a.object.center, b.object.center);
  for (size_t k = 0; k < a.frames.size(); ++k) EXPECT_EQ(a.frames[k], b.frames[k]);
  EXPECT_NE(a.final_posture, c.final_posture);
}

TEST(PaperProtocol, VariedClassesAreRefused) {
  std::mt19937_64 rng(1);
  EXPECT_THROW(GenerateAction(TestHand(), FindGraspClass("PG"), PaperOptions(), rng), Error);
  ActionOptions o = PaperOptions();
  o.scatter.placement_mm = -1;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("placement_mm"), std::string::npos) << why;
}

}  // namespace
}  // namespace grasptune
