#include <gtest/gtest.h>
#include <omp.h>

#include "nn/gmm.h"
#include "nn/mdn.h"
#include "nn/mlp.h"
#include "nn/random.h"
#include "test_problems.h"
#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

TrainOptions BishopOptions() {
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options.max_iterations = 500;
  o.optimizer_options.patience = 0;
  o.seed = 42;
  return o;
}

TEST(Mdn, RecoversTheBranchesOfBishopsProblem) {
  Eigen::MatrixXd x, t;
  testing::BishopData(1000, 1, &x, &t);
  Mdn mdn(1, 8, 3, 1);
  TrainingSummary s = TrainMdn(mdn, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), BishopOptions());
  Eigen::MatrixXd q(1, 1);
  q << 0.5;
  Mixture m = mdn.PredictMixture(q);
  std::vector<double> branches = testing::BishopBranches(0.5);
  ASSERT_EQ(branches.size(), 3u);
  for (double b : branches) {
    double nearest = 1e9;
    for (int j = 0; j < 3; ++j) nearest = std::min(nearest, std::abs(m.means[j](0, 0) - b));
    EXPECT_LT(nearest, 0.05) << "branch " << b << "; " << s.BriefReport();
  }
  EXPECT_NEAR(m.priors.row(0).sum(), 1.0, 1e-12);
  // The most probable kernel's mean is one of the branches, not their average.
  const double most = mdn.PredictMostProbable(q)(0, 0);
  double nearest = 1e9;
  for (double b : branches) nearest = std::min(nearest, std::abs(most - b));
  EXPECT_LT(nearest, 0.05);

  // Against a single Gaussian (K = 1) on held-out data.
  Eigen::MatrixXd xt, tt;
  testing::BishopData(500, 2, &xt, &tt);
  Mdn single(1, 8, 1, 1);
  TrainMdn(single, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), BishopOptions());
  const double nll3 = mdn.MeanNegLogLikelihood(xt, tt), nll1 = single.MeanNegLogLikelihood(xt, tt);
  EXPECT_LT(nll3, nll1 - 0.3) << "K=3 " << nll3 << " K=1 " << nll1;
}

TEST(Mdn, NllIsATrueLikelihood) {
  // One kernel, zero weights: the density is the Gaussian of the output
  // biases, so the NLL has a closed form.
  Mdn mdn(1, 2, 1, 2);
  mdn.parameters().setZero();
  const int m = 1 * (2 + 2);
  double* b2 = mdn.parameters().data() + 2 * (1 + 1) + m * 2;
  const double sigma = 0.5;
  b2[1] = std::log(sigma - mdn.sigma_floor());
  b2[2] = 0.3;
  b2[3] = -0.2;
  mdn.input_standardizer().Fit(Eigen::MatrixXd::Identity(2, 1));
  mdn.target_standardizer().mean = Eigen::RowVectorXd::Zero(2);
  mdn.target_standardizer().scale = Eigen::RowVectorXd::Ones(2);
  Eigen::MatrixXd x(1, 1), t(1, 2);
  x << 0.7;
  t << 1.0, 0.5;
  const double r2 = std::pow(1.0 - 0.3, 2) + std::pow(0.5 + 0.2, 2);
  const double expected = std::log(2 * M_PI) + 2 * std::log(sigma) + r2 / (2 * sigma * sigma);
  EXPECT_NEAR(mdn.MeanNegLogLikelihood(x, t), expected, 1e-12);
}

TEST(Mdn, HighestPeakReadoutWeighsPriorAgainstWidth) {
  // Two kernels, zero weights: kernel 0 has the larger prior (0.6, sigma 1),
  // kernel 1 the narrower width (0.4, sigma 0.5). Largest prior picks kernel
  // 0; eq. 48 scores log(0.6) - 2 log(1) = -0.51 against log(0.4) - 2 log(0.5)
  // = 0.47 and picks kernel 1. With equal widths both pick kernel 0.
  Mdn mdn(1, 2, 2, 2);
  mdn.parameters().setZero();
  double* b2 = mdn.parameters().data() + 2 * (1 + 1) + 8 * 2;
  b2[0] = std::log(0.6);
  b2[1] = std::log(0.4);
  b2[2] = std::log(1.0 - mdn.sigma_floor());
  b2[3] = std::log(0.5 - mdn.sigma_floor());
  b2[4] = 1.0, b2[5] = 2.0;    // kernel 0's mean
  b2[6] = -1.0, b2[7] = -3.0;  // kernel 1's mean
  mdn.input_standardizer().Fit(Eigen::MatrixXd::Identity(2, 1));
  mdn.target_standardizer().mean = Eigen::RowVectorXd::Zero(2);
  mdn.target_standardizer().scale = Eigen::RowVectorXd::Ones(2);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(3, 1, 0.2);
  const Eigen::MatrixXd prior = mdn.PredictMostProbable(x), peak = mdn.PredictHighestPeak(x);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(prior(i, 0), 1.0, 1e-12);
    EXPECT_NEAR(prior(i, 1), 2.0, 1e-12);
    EXPECT_NEAR(peak(i, 0), -1.0, 1e-12);
    EXPECT_NEAR(peak(i, 1), -3.0, 1e-12);
  }
  b2[3] = b2[2];
  EXPECT_NEAR(mdn.PredictHighestPeak(x)(0, 0), 1.0, 1e-12);
}

TEST(Mdn, InitialMixtureIsTheFittedGmm) {
  std::mt19937_64 data_rng(8);
  Eigen::MatrixXd t(300, 2);
  for (int i = 0; i < 300; ++i) {
    const double cx = (i % 3) * 4.0;
    t(i, 0) = cx + 0.3 * Normal(data_rng);
    t(i, 1) = -cx + 0.3 * Normal(data_rng);
  }
  Mdn mdn(2, 3, 3, 2);
  std::mt19937_64 rng(1);
  mdn.Init(t, rng);
  mdn.input_standardizer().Fit(Eigen::MatrixXd::Identity(3, 2));
  mdn.target_standardizer().mean = Eigen::RowVectorXd::Zero(2);
  mdn.target_standardizer().scale = Eigen::RowVectorXd::Ones(2);
  Mixture mix = mdn.PredictMixture(Eigen::MatrixXd::Zero(1, 2));
  // Output weights are small, so at any input the mixture is close to the
  // three clusters: priors ~1/3, centres near (0,0), (4,-4), (8,-8), widths ~0.3.
  for (int c = 0; c < 3; ++c) {
    double nearest = 1e9;
    int who = -1;
    for (int j = 0; j < 3; ++j) {
      double d = std::hypot(mix.means[j](0, 0) - 4.0 * c, mix.means[j](0, 1) + 4.0 * c);
      if (d < nearest) { nearest = d; who = j; }
    }
    EXPECT_LT(nearest, 0.6);
    EXPECT_NEAR(mix.priors(0, who), 1.0 / 3, 0.1);
    EXPECT_NEAR(mix.sigmas(0, who), 0.3, 0.15);
  }
}

TEST(Mdn, SameSeedSameBytes) {
  Eigen::MatrixXd x, t;
  testing::BishopData(200, 3, &x, &t);
  TrainOptions o = BishopOptions();
  o.optimizer_options.max_iterations = 30;
  o.restarts = 2;
  Mdn a(1, 5, 3, 1), b(1, 5, 3, 1);
  TrainMdn(a, x, t, {}, {}, o);
  TrainMdn(b, x, t, {}, {}, o);
  EXPECT_EQ(a.parameters(), b.parameters());
  o.seed = 43;
  Mdn c(1, 5, 3, 1);
  TrainMdn(c, x, t, {}, {}, o);
  EXPECT_NE(a.parameters(), c.parameters());
}

TEST(Mdn, SameBytesWhateverTheThreadCount) {
  // Training has no parallel region of its own; the thread count could only
  // enter through Eigen's products, which split across OpenMP threads once
  // their work passes Eigen's threshold (~50,000 multiply-adds) and then sum
  // in another order. So the problem is big enough for that: 3,000 samples
  // of 30 inputs, 20 hidden units (the first layer alone is 1.8M). The loss
  // pins its products to one thread; this checks that it does.
  std::mt19937_64 rng(7);
  const int n = 3000, d = 30;
  Eigen::MatrixXd x(n, d), t(n, 2);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = Normal(rng);
  for (int i = 0; i < n; ++i) {
    t(i, 0) = std::tanh(x.row(i).head(5).sum()) + 0.1 * Normal(rng);
    t(i, 1) = x(i, 7) * x(i, 8) + 0.1 * Normal(rng);
  }
  TrainOptions o = BishopOptions();
  o.optimizer_options.max_iterations = 8;
  Mdn one(d, 20, 3, 2), two(d, 20, 3, 2);
  const test_support::ScopedThreadCount threads(1);
  TrainMdn(one, x, t, {}, {}, o);
  threads.Set(2);
  TrainMdn(two, x, t, {}, {}, o);
  EXPECT_EQ(one.parameters(), two.parameters());
}

TEST(Mdn, SaveLoadRoundTrip) {
  Eigen::MatrixXd x, t;
  testing::BishopData(200, 3, &x, &t);
  TrainOptions o = BishopOptions();
  o.optimizer_options.max_iterations = 20;
  Mdn mdn(1, 4, 2, 1);
  TrainMdn(mdn, x, t, {}, {}, o);
  ArchiveWriter w("test");
  mdn.Save(w);
  const std::string bytes = w.Bytes();
  ArchiveReader r(bytes, "test", "mem");
  Mdn back = Mdn::Load(r);
  EXPECT_EQ(back.parameters(), mdn.parameters());
  EXPECT_EQ(back.kernels(), 2);
  EXPECT_EQ(back.PredictMostProbable(x), mdn.PredictMostProbable(x));
  EXPECT_EQ(back.MeanNegLogLikelihood(x, t), mdn.MeanNegLogLikelihood(x, t));
  std::string corrupt = bytes;
  corrupt[bytes.size() - 20] ^= 4;
  EXPECT_THROW({ ArchiveReader c(corrupt, "test", "mem"); Mdn::Load(c); }, Error);
  EXPECT_THROW({ ArchiveReader c(bytes.substr(0, 40), "test", "mem"); Mdn::Load(c); }, Error);
  std::string version = bytes;
  version[8] = 7;
  EXPECT_THROW({ ArchiveReader c(version, "test", "mem"); Mdn::Load(c); }, Error);
  // An MLP file is not an MDN file.
  ArchiveWriter mw("test");
  Mlp({1, 2, 1}).Save(mw);
  const std::string mlp_bytes = mw.Bytes();
  EXPECT_THROW({ ArchiveReader c(mlp_bytes, "test", "mem"); Mdn::Load(c); }, Error);
}

TEST(Mdn, BadInputIsAnError) {
  Mdn mdn(2, 3, 2, 1);
  TrainOptions o;
  EXPECT_THROW(TrainMdn(mdn, Eigen::MatrixXd::Zero(5, 3), Eigen::MatrixXd::Zero(5, 1), {}, {}, o), Error);
  EXPECT_THROW(TrainMdn(mdn, Eigen::MatrixXd::Zero(5, 2), Eigen::MatrixXd::Zero(5, 2), {}, {}, o), Error);
  EXPECT_THROW(mdn.PredictMostProbable(Eigen::MatrixXd::Zero(1, 2)), Error);
  EXPECT_THROW(Mdn(0, 3, 2, 1), Error);
  std::mt19937_64 rng(1);
  EXPECT_THROW(FitSphericalGmm(Eigen::MatrixXd(0, 2), 2, 5, rng), Error);
}

TEST(Standardizer, RoundTripAndConstantColumns) {
  Eigen::MatrixXd x(4, 2);
  x << 1, 5, 2, 5, 3, 5, 4, 5;
  Standardizer s;
  s.Fit(x);
  Eigen::MatrixXd z = s.Apply(x);
  EXPECT_NEAR(z.col(0).mean(), 0, 1e-12);
  EXPECT_NEAR(z.col(0).squaredNorm() / 3, 1, 1e-12);
  EXPECT_EQ(z.col(1), Eigen::VectorXd::Zero(4));
  EXPECT_LT((s.Invert(z) - x).norm(), 1e-12);
  EXPECT_THROW(s.Apply(Eigen::MatrixXd::Zero(2, 3)), Error);
  EXPECT_THROW(s.Fit(Eigen::MatrixXd(0, 2)), Error);
}

}  // namespace
}  // namespace grasptune
