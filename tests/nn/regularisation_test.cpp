// The generalisation aids of TrainOptions: the weight-decay prior, the shared
// input scale, the sigma floor and early stopping on the estimate's error.
#include <gtest/gtest.h>

#include "nn/mdn.h"
#include "nn/mlp.h"
#include "nn/mlp_core.h"
#include "nn/random.h"
#include "nn/training.h"
#include "util/error.h"

namespace grasptune {
namespace {

Eigen::MatrixXd UniformMatrix(int r, int c, std::mt19937_64& rng) {
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = Uniform(rng, -1.0, 1.0);
  return m;
}

TEST(Regularisation, WeightMaskSkipsBiases) {
  Eigen::VectorXd m = MlpWeightMask({3, 2, 1});
  ASSERT_EQ(m.size(), 3 * 2 + 2 + 2 * 1 + 1);
  EXPECT_EQ(m.head(6).sum(), 6);   // W1
  EXPECT_EQ(m.segment(6, 2).sum(), 0);  // b1
  EXPECT_EQ(m.segment(8, 2).sum(), 2);  // W2
  EXPECT_EQ(m[10], 0);  // b2
}

TEST(Regularisation, PenalizedMdnGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  Mdn mdn(4, 5, 3, 2);
  Eigen::MatrixXd x = UniformMatrix(30, 4, rng), t = UniformMatrix(30, 2, rng);
  mdn.Init(t, rng);
  MdnLoss nll(mdn, x, t);
  PenalizedFunction f(nll, MlpWeightMask({4, 5, 3 * 4}), 0.7);
  GradientCheckResult r = CheckGradient(f, mdn.parameters());
  EXPECT_TRUE(r.ok) << r.max_rel_error;
  // Known answer: the prior adds alpha/2 ||masked w||^2.
  const Eigen::VectorXd& w = mdn.parameters();
  const double prior = 0.35 * (MlpWeightMask({4, 5, 12}).array() * w.array().square()).sum();
  EXPECT_NEAR(f.Evaluate(w) - nll.Evaluate(w), prior, 1e-9 * std::max(1.0, prior));
}

TEST(Regularisation, SharedScaleKeepsRelativeSizes) {
  Eigen::MatrixXd x(4, 2);
  x << 0, 0, 2, 20, 4, 40, 6, 60;
  Standardizer s;
  s.FitSharedScale(x);
  EXPECT_DOUBLE_EQ(s.scale[0], s.scale[1]);
  Eigen::MatrixXd z = s.Apply(x);
  EXPECT_NEAR(z.col(1).norm() / z.col(0).norm(), 10.0, 1e-12);
  EXPECT_NEAR(z.colwise().mean().norm(), 0.0, 1e-12);
}

TEST(Regularisation, EstimateErrorIsTheMostProbableKernelsErrorInRawUnits) {
  std::mt19937_64 rng(5);
  Mdn mdn(3, 4, 3, 2);
  Eigen::MatrixXd x = UniformMatrix(25, 3, rng), t = UniformMatrix(25, 2, rng);
  t.col(1) *= 10;  // columns of different scale: standardised and raw errors rank differently
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options.max_iterations = 20;
  TrainMdn(mdn, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o);
  MdnEstimateError e(mdn, mdn.input_standardizer().Apply(x), mdn.target_standardizer().Apply(t));
  const double raw_mse = (mdn.PredictMostProbable(x) - t).rowwise().squaredNorm().mean();
  EXPECT_NEAR(e.Evaluate(mdn.parameters()), raw_mse, 1e-9 * raw_mse);
  Eigen::VectorXd g;
  EXPECT_THROW(e.EvaluateWithGradient(mdn.parameters(), &g), Error);
}

TEST(Regularisation, EarlyStoppingScoresTheEstimateAsGridSelectionDoes) {
  // The best validation score that TrainMdn reports is the raw mean squared
  // error of the estimate of the network it keeps: the number the bank's grid
  // selection compares across grid points.
  std::mt19937_64 rng(9);
  Mdn mdn(3, 5, 3, 2);
  Eigen::MatrixXd x = UniformMatrix(40, 3, rng), t = UniformMatrix(40, 2, rng);
  Eigen::MatrixXd xv = UniformMatrix(15, 3, rng), tv = UniformMatrix(15, 2, rng);
  t.col(0) *= 30;
  tv.col(0) *= 30;
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options.max_iterations = 40;
  o.validate_estimate = true;
  const TrainingSummary s = TrainMdn(mdn, x, t, xv, tv, o);
  const double raw_mse = (mdn.PredictMostProbable(xv) - tv).rowwise().squaredNorm().mean();
  EXPECT_NEAR(s.best_validation_loss, raw_mse, 1e-9 * raw_mse);
}

TEST(Regularisation, TrainMdnAppliesTheSigmaFloorAndRejectsBadOptions) {
  std::mt19937_64 rng(7);
  Mdn mdn(2, 3, 2, 1);
  Eigen::MatrixXd x = UniformMatrix(20, 2, rng), t = UniformMatrix(20, 1, rng);
  TrainOptions o;
  o.optimizer_options.max_iterations = 5;
  o.sigma_floor = 0.25;
  TrainMdn(mdn, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o);
  EXPECT_EQ(mdn.sigma_floor(), 0.25);
  EXPECT_GE(mdn.PredictMixture(x).sigmas.minCoeff(), 0.25);
  o.weight_decay = -1;
  EXPECT_THROW(TrainMdn(mdn, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o), Error);
}

// A few-sample inverse problem with many weak inputs: a noisy linear map from
// 20 inputs (half of them low-variance noise) to 4 targets. Early stopping on
// the estimate's validation error, the shared input scale and the width floor
// must generalise: held-out error well below predicting the mean.
TEST(Regularisation, FewSampleMdnGeneralisesWithTheseAids) {
  std::mt19937_64 rng(11);
  auto make = [&](int n, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
    Eigen::MatrixXd z = UniformMatrix(n, 4, rng);
    *t = z;
    *x = Eigen::MatrixXd(n, 20);
    for (int c = 0; c < 10; ++c) x->col(c) = z.col(c % 4) + 0.05 * UniformMatrix(n, 1, rng);
    x->rightCols(10) = 0.02 * UniformMatrix(n, 10, rng);
  };
  Eigen::MatrixXd x, t, xv, tv, xt, tt;
  make(60, &x, &t);
  make(60, &xv, &tv);
  make(400, &xt, &tt);
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options.max_iterations = 300;
  o.optimizer_options.patience = 100;
  o.validate_estimate = true;
  o.shared_input_scale = true;
  o.sigma_floor = 0.3;
  Mdn mdn(20, 7, 3, 4);
  TrainMdn(mdn, x, t, xv, tv, o);
  const Eigen::MatrixXd e = mdn.PredictMostProbable(xt);
  const double rms = (e - tt).squaredNorm() / (tt.rowwise() - tt.colwise().mean()).squaredNorm();
  EXPECT_LT(rms, 0.2);
}

}  // namespace
}  // namespace grasptune
