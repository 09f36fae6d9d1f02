// The losses are snapshots: they copy the sizes of the network they are built
// for and keep no reference to it, and they hold no state that a const call
// changes (the batch order is the optimizer's and is passed in).
#include <gtest/gtest.h>

#include <random>

#include "nn/batching.h"
#include "nn/mdn.h"
#include "nn/mlp.h"

namespace grasptune {
namespace {

Eigen::MatrixXd Gaussian(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m(r, c) = n(rng);
  return m;
}

TEST(LossSnapshot, AnMdnLossOutlivesAChangeOfItsNetwork) {
  std::mt19937_64 rng(3);
  Mdn mdn(3, 4, 2, 2);
  const Eigen::MatrixXd t = Gaussian(12, 2, rng);
  mdn.Init(t, rng);
  const Eigen::VectorXd w = mdn.parameters();
  MdnLoss loss(mdn, Gaussian(12, 3, rng), t);
  const int n = loss.num_parameters();
  const double e = loss.Evaluate(w);
  mdn = Mdn(5, 7, 3, 2);  // the network the loss was built for is gone
  EXPECT_EQ(loss.num_parameters(), n);
  EXPECT_EQ(loss.Evaluate(w), e);
}

TEST(LossSnapshot, AnMdnEstimateErrorKeepsItsNetworksScale) {
  std::mt19937_64 rng(4);
  Mdn mdn(3, 4, 2, 2);
  const Eigen::MatrixXd t = Gaussian(12, 2, rng);
  mdn.Init(t, rng);
  mdn.target_standardizer().Fit(t);
  const Eigen::VectorXd w = mdn.parameters();
  MdnEstimateError score(mdn, Gaussian(12, 3, rng), t);
  const int n = score.num_parameters();
  const double e = score.Evaluate(w);
  mdn = Mdn(2, 2, 1, 2);
  EXPECT_EQ(score.num_parameters(), n);
  EXPECT_EQ(score.Evaluate(w), e);
}

TEST(LossSnapshot, AnMlpLossOutlivesAChangeOfItsNetwork) {
  std::mt19937_64 rng(5);
  Mlp mlp({3, 4, 2});
  mlp.InitRandom(rng);
  const Eigen::VectorXd w = mlp.parameters();
  MlpLoss loss(mlp, Gaussian(10, 3, rng), Gaussian(10, 2, rng));
  const int n = loss.num_parameters();
  const double e = loss.Evaluate(w);
  mlp = Mlp({3, 9, 9, 2});
  EXPECT_EQ(loss.num_parameters(), n);
  EXPECT_EQ(loss.Evaluate(w), e);
}

TEST(LossSnapshot, BatchesFollowTheOrderPassedIn) {
  // Two orders evaluated alternately on one loss: each batch is the same as
  // on its own, so nothing of one call leaks into the next.
  std::mt19937_64 rng(6);
  Mlp mlp({2, 3, 1});
  mlp.InitRandom(rng);
  const Eigen::MatrixXd x = Gaussian(9, 2, rng), t = Gaussian(9, 1, rng);
  const MlpLoss loss(mlp, x, t);
  ASSERT_EQ(loss.num_samples(), 9);
  std::vector<int> a, b;
  ShuffleOrder(a, 9, 1);
  ShuffleOrder(b, 9, 2);
  ASSERT_NE(a, b);
  Eigen::VectorXd g;
  for (int batch = 0; batch < loss.num_batches(4); ++batch) {
    const double ea = loss.EvaluateBatchWithGradient(mlp.parameters(), a, batch, 4, &g);
    const double eb = loss.EvaluateBatchWithGradient(mlp.parameters(), b, batch, 4, &g);
    // The batch of `a` by hand: its rows only.
    Eigen::MatrixXd xa(0, 2), ta(0, 1);
    for (int j = batch * 4; j < std::min(9, batch * 4 + 4); ++j) {
      xa.conservativeResize(xa.rows() + 1, 2);
      ta.conservativeResize(ta.rows() + 1, 1);
      xa.row(xa.rows() - 1) = x.row(a[size_t(j)]);
      ta.row(ta.rows() - 1) = t.row(a[size_t(j)]);
    }
    EXPECT_DOUBLE_EQ(ea, MlpLoss(mlp, xa, ta).Evaluate(mlp.parameters()));
    EXPECT_EQ(loss.EvaluateBatchWithGradient(mlp.parameters(), a, batch, 4, &g), ea);
    EXPECT_EQ(loss.EvaluateBatchWithGradient(mlp.parameters(), b, batch, 4, &g), eb);
  }
}

}  // namespace
}  // namespace grasptune
