#include "grasp/action.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "util/error.h"
#include "../hand/hand_test_util.h"

namespace grasptune {
namespace {

GraspAction Make(const std::string& cls, uint64_t seed, double noise = 1.0) {
  std::mt19937_64 rng(seed);
  ActionOptions o;
  o.sensor_noise_deg = noise;
  return GenerateAction(TestHand(), FindGraspClass(cls), o, rng);
}

constexpr int kSeeds = 30;

// Plain loops here and below: Eigen's vectorised reductions and products trip
// GCC 12 false -Wmaybe-uninitialized warnings with AVX-512.
double MaxAbs(const JointAngles& a) {
  double m = 0;
  for (int i = 0; i < kNumAngles; ++i) m = std::max(m, std::abs(a[i]));
  return m;
}

// A contact digit misses its object in about 1 action in 2,400 with either
// scatter model (measured over 600 seeds of every class: a placement that
// leaves the pinky's closing path beside a ball); at most one miss here.
TEST(Action, EveryClassTouchesWithoutPenetrating) {
  int misses = 0;
  for (const GraspClass& g : GraspClasses()) {
    for (int s = 0; s < kSeeds; ++s) {
      const GraspAction a = Make(g.name, 100 + s);
      const ContactReport r = MeasureContact(TestHand(), a.final_posture, a.object);
      EXPECT_LE(r.max_penetration_mm, 1.0) << g.name << " seed " << s;
      bool missed = false;
      for (Digit d : g.contact_digits) {
        EXPECT_LE(r.gap_mm[int(d)], 30.0) << g.name << " seed " << s << " digit " << int(d);
        missed = missed || r.gap_mm[int(d)] > 2.0;
      }
      if (missed) std::printf("%s seed %d: a contact digit misses its object\n", g.name.c_str(), s);
      misses += missed;
      // The object size is drawn from the class range.
      EXPECT_GE(2000 * a.object.radius, g.min_size_mm - 1e-9);
      EXPECT_LE(2000 * a.object.radius, g.max_size_mm + 1e-9);
    }
  }
  EXPECT_LE(misses, 1);
}

TEST(Action, ContactIsSkinNotTipJoints) {
  // The tip joints sit inside the fingertips: at a PG contact the index tip
  // joint must be clearly away from the surface while its skin touches.
  const GraspAction a = Make("PG", 5);
  const auto g = TestHand().JointTransforms(a.final_posture);
  const double joint_gap = a.object.SignedDistance(g[TestHand().JointIndex("index-finger-tip")].translation().cast<double>());
  EXPECT_GT(joint_gap, 0.003);
  EXPECT_LE(MeasureContact(TestHand(), a.final_posture, a.object).gap_mm[int(Digit::kIndex)], 2.0);
}

TEST(Action, ApertureOpensThenClosesAtTwoThirdsOfTheMovement) {
  double mean_recorded = 0;
  int n = 0, outside = 0;
  for (const GraspClass& g : GraspClasses()) {
    for (int s = 0; s < kSeeds; ++s) {
      // Noise-free: the planned aperture peak of every action.
      // The planned peak lies at 0.63-0.71 of the movement; the digits'
      // timing jitter and the frame grid (1/59) move the measured one out of
      // 0.6-0.75 in about 0.3-0.5% of actions (7 and 11 of 2,400 measured
      // with the two scatter models): never beyond 0.55-0.8, rarely outside.
      const GraspAction clean = Make(g.name, 300 + s, 0.0);
      EXPECT_GE(clean.peak_aperture_fraction, 0.55) << g.name << " seed " << s;
      EXPECT_LE(clean.peak_aperture_fraction, 0.8) << g.name << " seed " << s;
      outside += clean.peak_aperture_fraction < 0.6 || clean.peak_aperture_fraction > 0.75;
      const double first = GripApertureMm(TestHand(), clean.frames.front());
      const double last = GripApertureMm(TestHand(), clean.frames.back());
      const int k = int(std::lround(clean.peak_aperture_fraction * (clean.frames.size() - 1)));
      const double peak = GripApertureMm(TestHand(), clean.frames[k]);
      EXPECT_GT(peak, first + 5) << g.name << " seed " << s << " peak at " << clean.peak_aperture_fraction;
      EXPECT_GT(peak, last + 5) << g.name << " seed " << s;
      // Recorded (1 degree noise): the argmax scatters, its mean does not.
      const GraspAction rec = Make(g.name, 300 + s);
      EXPECT_GE(rec.peak_aperture_fraction, 0.4);
      EXPECT_LE(rec.peak_aperture_fraction, 0.85);
      mean_recorded += rec.peak_aperture_fraction;
      ++n;
    }
  }
  mean_recorded /= n;
  EXPECT_LE(outside, 2);
  EXPECT_GE(mean_recorded, 0.6);
  EXPECT_LE(mean_recorded, 0.75);
}

// Cyclic Jacobi rotations: eigenvalues of a small symmetric matrix.
std::vector<double> SymmetricEigenvalues(double (&a)[kNumAngles][kNumAngles]) {
  constexpr int n = kNumAngles;
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-20) break;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = 0.5 * std::atan2(2 * a[p][q], a[q][q] - a[p][p]);
        const double c = std::cos(theta), s = std::sin(theta);
        for (int k = 0; k < n; ++k) {  // rows p, q
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {  // columns p, q
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::vector<double> ev(n);
  for (int i = 0; i < n; ++i) ev[i] = a[i][i];
  return ev;
}

TEST(Action, JacobiEigenvaluesKnownAnswer) {
  double a[kNumAngles][kNumAngles] = {};
  for (int i = 0; i < kNumAngles; ++i) a[i][i] = i + 1;
  a[0][1] = a[1][0] = 1;  // block [[1,1],[1,2]]: (3 +- sqrt 5) / 2
  std::vector<double> ev = SymmetricEigenvalues(a);
  std::sort(ev.begin(), ev.end());
  EXPECT_NEAR(ev[0], (3 - std::sqrt(5.0)) / 2, 1e-10);
  EXPECT_NEAR(ev[15], 16, 1e-10);
}

double PeakApertureMm(const GraspAction& a) {
  double m = 0;
  for (const JointAngles& f : a.frames) m = std::max(m, GripApertureMm(TestHand(), f));
  return m;
}

TEST(Action, LargerObjectsOpenTheHandWider) {
  // Least-squares slope of peak aperture on object size within PG, and the
  // ordering between the small-object and large-object classes.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, wh = 0, pg = 0;
  for (int s = 0; s < kSeeds; ++s) {
    const GraspAction a = Make("PG", 500 + s, 0.0);
    const double x = 2000 * a.object.radius, y = PeakApertureMm(a);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    pg += y / kSeeds;
    wh += PeakApertureMm(Make("WH", 500 + s, 0.0)) / kSeeds;
  }
  const double slope = (kSeeds * sxy - sx * sy) / (kSeeds * sxx - sx * sx);
  EXPECT_GT(slope, 0.4);
  EXPECT_LT(slope, 1.3);
  EXPECT_GT(wh, pg + 20);
}

TEST(Action, AllFramesWithinJointLimits) {
  for (const GraspClass& g : GraspClasses()) {
    for (int s = 0; s < 10; ++s) {
      const GraspAction a = Make(g.name, 700 + s, 3.0);  // heavy noise still saturates
      ASSERT_EQ(a.frames.size(), 60u);
      for (const JointAngles& f : a.frames) EXPECT_TRUE(WithinLimits(f)) << g.name;
      EXPECT_TRUE(WithinLimits(a.final_posture)) << g.name;
    }
  }
}

TEST(Action, LastFrameIsTheContactPostureUpToSensorNoise) {
  const GraspAction clean = Make("WH", 9, 0.0);
  EXPECT_LT(MaxAbs(clean.frames.back() - clean.final_posture), 1e-9);
  const GraspAction noisy = Make("WH", 9, 1.0);
  const JointAngles diff = noisy.frames.back() - noisy.final_posture;
  EXPECT_GT(MaxAbs(diff), 0.05);
  EXPECT_LT(MaxAbs(diff), 6);  // 6 sigma
  // The noise is what separates the two: the contact posture is identical.
  EXPECT_EQ(noisy.final_posture, clean.final_posture);
}

TEST(Action, SameSeedSameActionDifferentSeedDifferentAction) {
  const GraspAction a = Make("PG", 42), b = Make("PG", 42), c = Make("PG", 43);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k) EXPECT_EQ(a.frames[k], b.frames[k]);
  EXPECT_EQ(a.object.center, b.object.center);
  EXPECT_EQ(a.peak_aperture_fraction, b.peak_aperture_fraction);
  EXPECT_NE(a.final_posture, c.final_posture);
}

TEST(Action, ActionsOfOneClassVaryLikeRepeatedRecordings) {
  // Object size, placement and resting fingers differ between trials: the
  // final postures must spread by several degrees, not collapse onto one.
  std::vector<JointAngles> f;
  for (int s = 0; s < 20; ++s) f.push_back(Make("PG", 800 + s).final_posture);
  double sd[kNumAngles];
  for (int i = 0; i < kNumAngles; ++i) {
    double m = 0, v = 0;
    for (const JointAngles& a : f) m += a[i] / f.size();
    for (const JointAngles& a : f) v += (a[i] - m) * (a[i] - m) / f.size();
    sd[i] = std::sqrt(v);
  }
  EXPECT_GT(sd[kIndexMcp], 2.0);
  EXPECT_GT(sd[kThumbCmcFlex], 2.0);
  EXPECT_GT(sd[kRingMcp], 3.0);  // non-contact finger
}

TEST(Action, FinalPosturesFollowTwoPosturalSynergies) {
  // Santello et al. 1998: the first two principal components of static grasp
  // postures carry more than 80% of the variance.
  std::vector<JointAngles> x;
  for (int s = 0; s < 20; ++s) {
    x.push_back(Make("PG", 900 + s).final_posture);
    x.push_back(Make("WH", 900 + s).final_posture);
  }
  double mean[kNumAngles] = {};
  for (const JointAngles& a : x)
    for (int i = 0; i < kNumAngles; ++i) mean[i] += a[i] / x.size();
  double cov[kNumAngles][kNumAngles];
  for (int i = 0; i < kNumAngles; ++i)
    for (int j = 0; j < kNumAngles; ++j) {
      double c = 0;
      for (const JointAngles& a : x) c += (a[i] - mean[i]) * (a[j] - mean[j]);
      cov[i][j] = c / (x.size() - 1);
    }
  std::vector<double> ev = SymmetricEigenvalues(cov);
  std::sort(ev.rbegin(), ev.rend());
  double total = 0;
  for (double e : ev) total += e;
  const double share = (ev[0] + ev[1]) / total;
  std::cout << "synergy share of PC1+PC2: " << share << "\n";
  EXPECT_GE(share, 0.8);
  EXPECT_LT(share, 0.99);  // not degenerate: higher components carry detail
}

TEST(Action, InvalidOptionsAreRejected) {
  ActionOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.frames = 1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("frames"), std::string::npos);
  std::mt19937_64 rng(1);
  EXPECT_THROW(GenerateAction(TestHand(), FindGraspClass("PG"), o, rng), Error);
  o = ActionOptions{};
  o.sensor_noise_deg = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("noise"), std::string::npos);
}

TEST(Action, CloseOnObjectStopsAtTheSkin) {
  // A ball right in front of the palm: closing from the open hand must stop
  // every finger at the surface, not pass through it.
  const GraspClass& wh = FindGraspClass("WH");
  std::mt19937_64 rng(3);
  const GraspObject ball = PlaceObject(TestHand(), wh, wh.open, 0.065, rng);
  const JointAngles closed = CloseOnObject(TestHand(), wh, ball, wh.open);
  const ContactReport r = MeasureContact(TestHand(), closed, ball);
  EXPECT_LE(r.max_penetration_mm, 1.0);
  for (int d = 0; d < kNumDigits; ++d) EXPECT_LE(r.gap_mm[d], 2.0) << d;
  // Without an object in the way the fingers go all the way to the path end.
  GraspObject far = ball;
  far.center += Eigen::Vector3d(-1, 0, 0);
  const JointAngles free_close = CloseOnObject(TestHand(), wh, far, wh.open);
  EXPECT_NEAR(free_close[kIndexMcp], wh.closed[kIndexMcp], 1e-9);
  EXPECT_GT(free_close[kIndexMcp], closed[kIndexMcp] + 10);
}

}  // namespace
}  // namespace grasptune
