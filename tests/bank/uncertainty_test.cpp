#include "bank/uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

namespace grasptune {
namespace {

// An MDN whose output layer is its bias alone, so its mixture is known by
// hand: priors 0.75 / 0.25, widths 0.5 and 2 (standardised), means 0 and 1
// (standardised), target scale s_d = 1 + d and mean 10 d in raw degrees.
Mdn HandMadeMdn() {
  Mdn mdn(1, 1, 2, kNumAngles);
  mdn.set_sigma_floor(0);
  const int m = 2 * (2 + kNumAngles);
  Eigen::VectorXd& w = mdn.parameters();
  EXPECT_EQ(w.size(), 1 + 1 + m + m) << "MDN parameter layout changed";
  Eigen::Ref<Eigen::VectorXd> b2 = w.tail(m);
  b2.setZero();
  b2[0] = std::log(3.0);  // logits ln 3, 0: priors 3/4, 1/4
  b2[2] = std::log(0.5);  // widths 0.5 and 2
  b2[3] = std::log(2.0);
  for (int d = 0; d < kNumAngles; ++d) b2[4 + kNumAngles + d] = 1.0;  // kernel 1's mean, standardised
  mdn.input_standardizer().mean = Eigen::RowVectorXd::Zero(1);
  mdn.input_standardizer().scale = Eigen::RowVectorXd::Ones(1);
  mdn.target_standardizer().mean = Eigen::RowVectorXd::LinSpaced(kNumAngles, 0, 10.0 * (kNumAngles - 1));
  mdn.target_standardizer().scale = Eigen::RowVectorXd::LinSpaced(kNumAngles, 1, kNumAngles);
  return mdn;
}

TEST(MixtureMoments, MatchAHandComputation) {
  const Mdn mdn = HandMadeMdn();
  Eigen::MatrixXd x(3, 1);
  x << -1, 0, 2.5;  // the bias alone: the same mixture for any input
  const MixtureMoments m = ComputeMixtureMoments(mdn, x);
  ASSERT_EQ(m.kernel_sd.rows(), 3);
  ASSERT_EQ(m.kernel_sd.cols(), kNumAngles);
  // Raw mixture mean m_d + s_d / 4; variance
  // 3/4 ((s/2)^2 + (s/4)^2) + 1/4 ((2 s)^2 + (3 s / 4)^2) = 1.375 s^2.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.most_probable[i], 0);
    for (int d = 0; d < kNumAngles; ++d) {
      const double s = 1 + d;
      EXPECT_NEAR(m.kernel_sd(i, d), 0.5 * s, 1e-12);
      EXPECT_NEAR(m.mixture_sd(i, d), std::sqrt(1.375) * s, 1e-12);
    }
  }
}

TEST(MixtureMoments, MostProbableKernelFollowsThePriors) {
  Mdn mdn = HandMadeMdn();
  const int m = 2 * (2 + kNumAngles);
  Eigen::Ref<Eigen::VectorXd> b2 = mdn.parameters().tail(m);
  b2[0] = 0;
  b2[1] = std::log(3.0);  // now kernel 1 (width 2) is the most probable
  const MixtureMoments mm = ComputeMixtureMoments(mdn, Eigen::MatrixXd::Zero(1, 1));
  EXPECT_EQ(mm.most_probable[0], 1);
  EXPECT_NEAR(mm.kernel_sd(0, 0), 2.0, 1e-12);
  // 1/4 ((s/2)^2 + (3s/4)^2) + 3/4 ((2s)^2 + (s/4)^2) = 3.25 s^2, s = 1.
  EXPECT_NEAR(mm.mixture_sd(0, 0), std::sqrt(3.25), 1e-12);
}

}  // namespace
}  // namespace grasptune
