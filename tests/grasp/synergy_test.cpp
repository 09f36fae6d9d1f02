// Synergy-shaped posture scatter: exact marginal SDs, variance in the span of
// the synergies, and paper-protocol repeats whose deviations lie mostly in a
// few directions (unlike the independent model's).
#include "grasp/synergy.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "grasp/action.h"
#include "grasp/grasp_class.h"
#include "util/error.h"
#include "../hand/hand_test_util.h"

namespace grasptune {
namespace {

// Covariance of the rows of `x` (samples x 16).
Eigen::MatrixXd SynergyCovariance(const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd c = x.rowwise() - x.colwise().mean();
  return c.transpose() * c / double(x.rows() - 1);
}

// Share of the total variance held by the top `k` principal components.
double SynergyTopShare(const Eigen::MatrixXd& x, int k) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(SynergyCovariance(x));
  const Eigen::VectorXd ev = es.eigenvalues().reverse();
  return ev.head(k).sum() / ev.sum();
}

TEST(Synergy, DeviationsHaveTheRequestedMarginalSds) {
  const std::vector<Synergy> syn = FinalPostureSynergies(FindGraspClass("PG", GraspProtocol::kPaper));
  JointAngles sd;
  for (int i = 0; i < kNumAngles; ++i) sd[i] = 2 + 0.25 * i;
  constexpr int kN = 20000;
  std::mt19937_64 rng(3);
  Eigen::MatrixXd x(kN, kNumAngles);
  for (int n = 0; n < kN; ++n) x.row(n) = DrawSynergyDeviation(syn, sd, 1.0, rng).transpose();
  const Eigen::MatrixXd cov = SynergyCovariance(x);
  for (int i = 0; i < kNumAngles; ++i) EXPECT_NEAR(std::sqrt(cov(i, i)), sd[i], 0.03 * sd[i]) << "angle " << i;
  // Outside the span of the synergy directions only the residual remains:
  // 1 degree^2 per dimension of the complement.
  const Eigen::MatrixXd dir = SynergyDirections(syn, sd, 1.0);
  ASSERT_EQ(dir.cols(), Eigen::Index(syn.size()));
  const Eigen::MatrixXd q = dir.householderQr().householderQ() * Eigen::MatrixXd::Identity(kNumAngles, dir.cols());
  const Eigen::MatrixXd outside = x - x * q * q.transpose();
  const double per_angle = SynergyCovariance(outside).trace() / double(kNumAngles - dir.cols());
  EXPECT_NEAR(per_angle, 1.0, 0.05);
}

TEST(Synergy, EveryAngleLoadsOnASynergyOfThePaperClasses) {
  for (const char* cls : {"PG", "WH"}) {
    const std::vector<Synergy> syn = FinalPostureSynergies(FindGraspClass(cls, GraspProtocol::kPaper));
    for (int i = 0; i < kNumAngles; ++i) {
      double n2 = 0;
      for (const auto& s : syn) n2 += s.loading[i] * s.loading[i];
      EXPECT_GT(n2, 0.01) << cls << " angle " << i;
    }
  }
  for (int i = 0; i < kNumAngles; ++i) {
    double n2 = 0;
    for (const auto& s : RestingSynergies()) n2 += s.loading[i] * s.loading[i];
    EXPECT_GT(n2, 0.01) << "resting, angle " << i;
  }
}

TEST(Synergy, AnAngleWithoutLoadingScattersOnItsOwn) {
  std::vector<Synergy> syn(1);
  syn[0].loading[kIndexMcp] = 1;
  const JointAngles sd = JointAngles::Constant(3);
  std::mt19937_64 rng(5);
  constexpr int kN = 20000;
  Eigen::MatrixXd x(kN, kNumAngles);
  for (int n = 0; n < kN; ++n) x.row(n) = DrawSynergyDeviation(syn, sd, 0.5, rng).transpose();
  const Eigen::MatrixXd cov = SynergyCovariance(x);
  EXPECT_NEAR(std::sqrt(cov(kThumbIp, kThumbIp)), 3, 0.1);
  EXPECT_NEAR(std::sqrt(cov(kIndexMcp, kIndexMcp)), 3, 0.1);
}

TEST(Synergy, ModelNamesRoundTrip) {
  for (ScatterModel m : {ScatterModel::kSynergy, ScatterModel::kIndependent})
    EXPECT_EQ(StringToScatterModel(ScatterModelToString(m)), m);
  try {
    StringToScatterModel("pca");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("synergy"), std::string::npos) << e.what();
  }
}

// Variance per dimension outside the top `k` principal components.
double SynergyVarianceOutside(const Eigen::MatrixXd& x, int k) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(SynergyCovariance(x));
  const Eigen::VectorXd ev = es.eigenvalues().reverse();
  return ev.tail(ev.size() - k).sum() / double(ev.size() - k);
}

// The starting postures of 150 paper-protocol repeats (recorded: 1 degree
// sensor noise included). With synergies, outside the three synergy
// directions only the 1-degree residual and the noise remain (2 deg^2 per
// dimension); drawn independently, every direction keeps several deg^2.
// Final postures also carry the placement scatter (closing onto a moved
// object), which dominates them in both models (printed, not asserted); the
// same seed gives the same action.
TEST(Synergy, PaperRepeatsVaryAlongAFewDirections) {
  for (const char* cls : {"PG", "WH"}) {
    const GraspClass& g = FindGraspClass(cls, GraspProtocol::kPaper);
    double outside[2], final_share[2];
    for (ScatterModel m : {ScatterModel::kSynergy, ScatterModel::kIndependent}) {
      ActionOptions o;
      o.protocol = GraspProtocol::kPaper;
      o.scatter_model = m;
      o.frames = 5;
      constexpr int kN = 150;
      Eigen::MatrixXd start(kN, kNumAngles), final(kN, kNumAngles);
      for (int s = 0; s < kN; ++s) {
        std::mt19937_64 rng(900 + s), again(900 + s);
        const GraspAction a = GenerateAction(TestHand(), g, o, rng);
        EXPECT_EQ(a.final_posture, GenerateAction(TestHand(), g, o, again).final_posture);
        final.row(s) = a.final_posture.transpose();
        start.row(s) = a.frames.front().transpose();
      }
      const int k = m == ScatterModel::kSynergy ? 0 : 1;
      outside[k] = SynergyVarianceOutside(start, 3);
      final_share[k] = SynergyTopShare(final, 3);
    }
    std::printf("%s: start-posture variance outside the top 3 directions: synergy %.2f, independent %.2f deg^2; "
                "final postures' top-3 share: synergy %.2f, independent %.2f\n",
                cls, outside[0], outside[1], final_share[0], final_share[1]);
    EXPECT_LT(outside[0], 2.6) << cls;
    EXPECT_GT(outside[1], 2 * outside[0]) << cls;
  }
}

TEST(Synergy, ResidualLargerThanAnSdIsRefused) {
  ActionOptions o;
  o.protocol = GraspProtocol::kPaper;
  o.scatter.residual_deg = 2.5;  // above half of start_flex_deg (4)
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("residual_deg"), std::string::npos) << why;
  o.scatter_model = ScatterModel::kIndependent;
  EXPECT_TRUE(o.IsValid(&why)) << why;
}

}  // namespace
}  // namespace grasptune
