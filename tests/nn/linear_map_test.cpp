#include "nn/linear_map.h"

#include <gtest/gtest.h>

#include <random>

#include "util/error.h"
#include "util/linalg.h"

namespace grasptune {
namespace {

struct LinearData {
  Eigen::MatrixXd x, t, xv, tv, a;
  Eigen::RowVectorXd b;
};

// t = x A + b + noise, D = 6 inputs, 3 outputs.
LinearData MakeLinear(double noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  LinearData d;
  d.a = Eigen::MatrixXd::NullaryExpr(6, 3, [&] { return g(rng); });
  d.b = Eigen::RowVectorXd::NullaryExpr(3, [&] { return 10 * g(rng); });
  auto make = [&](int n, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
    *x = Eigen::MatrixXd::NullaryExpr(n, 6, [&] { return 2 + 3 * g(rng); });
    *t = ((*x) * d.a).rowwise() + d.b;
    *t += Eigen::MatrixXd::NullaryExpr(n, 3, [&] { return noise * g(rng); });
  };
  make(200, &d.x, &d.t);
  make(100, &d.xv, &d.tv);
  return d;
}

TEST(Ridge, RecoversAnExactLinearMap) {
  const LinearData d = MakeLinear(0, 1);
  const LinearMap m = FitRidge(d.x, d.t, d.xv, d.tv);
  EXPECT_EQ(m.factor, 0);  // no noise: no penalty beats the unpenalised fit
  EXPECT_LT((m.w - d.a).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.Apply(d.xv) - d.tv).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT(m.validation_mse, 1e-12);
}

TEST(Ridge, PenaltyChosenOnValidationWhenTheDataAreNoisy) {
  // Few noisy training frames: the validation error must pick a penalty that
  // predicts better than the least-squares fit would.
  LinearData d = MakeLinear(8, 2);
  d.x.conservativeResize(12, Eigen::NoChange);
  d.t.conservativeResize(12, Eigen::NoChange);
  const LinearMap m = FitRidge(d.x, d.t, d.xv, d.tv);
  EXPECT_GT(m.factor, 0);
  LinearMap plain = m;
  const Eigen::MatrixXd xc = d.x.rowwise() - d.x.colwise().mean();
  plain.w = SolveSymmetric(xc.transpose() * xc, xc.transpose() * (d.t.rowwise() - d.t.colwise().mean()));
  const double plain_mse = (plain.Apply(d.xv) - d.tv).rowwise().squaredNorm().mean();
  EXPECT_LT(m.validation_mse, plain_mse);
}

TEST(Ridge, SaveLoadRoundTripAndEmptyMap) {
  const LinearData d = MakeLinear(0.5, 3);
  const LinearMap m = FitRidge(d.x, d.t, d.xv, d.tv);
  ArchiveWriter w("test");
  m.Save(w, "skip");
  LinearMap().Save(w, "none");
  const std::string bytes = w.Bytes();
  ArchiveReader r(bytes, "test", "memory");
  LinearMap back, none;
  back.Load(r, "skip");
  none.Load(r, "none");
  EXPECT_EQ(back.w, m.w);
  EXPECT_EQ(back.x_mean, m.x_mean);
  EXPECT_EQ(back.t_mean, m.t_mean);
  EXPECT_EQ(back.lambda, m.lambda);
  EXPECT_TRUE(none.empty());
  EXPECT_THROW(none.Apply(d.x), Error);
}

TEST(Ridge, ShrinkingTowardsAPriorSpansPriorToFreeFit) {
  const LinearData d = MakeLinear(1, 5);
  const LinearData other = MakeLinear(1, 6);  // a different map as the prior
  const LinearMap prior = FitRidge(other.x, other.t, other.xv, other.tv);
  // c = 0: the correction is unpenalised, so prior + correction is the free fit.
  const LinearMap free = FitRidge(d.x, d.t, d.xv, d.tv, {0});
  const LinearMap towards0 = FitRidgeTowards(prior, d.x, d.t, d.xv, d.tv, {0});
  EXPECT_LT((towards0.Apply(d.xv) - free.Apply(d.xv)).cwiseAbs().maxCoeff(), 1e-8);
  // c = infinity: the prior's weights, only the mean moved to the data's.
  const LinearMap towards_inf = FitRidgeTowards(prior, d.x, d.t, d.xv, d.tv, {INFINITY});
  EXPECT_LT((towards_inf.w - prior.w).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::RowVectorXd mean_error = (towards_inf.Apply(d.x) - d.t).colwise().mean();
  EXPECT_LT(mean_error.cwiseAbs().maxCoeff(), 1e-9);
  // Chosen on validation: never worse there than either end.
  const LinearMap chosen = FitRidgeTowards(prior, d.x, d.t, d.xv, d.tv, {0, 1, 100, INFINITY});
  EXPECT_LE(chosen.validation_mse, towards0.validation_mse);
  EXPECT_LE(chosen.validation_mse, towards_inf.validation_mse);
  EXPECT_THROW(FitRidgeTowards(LinearMap(), d.x, d.t, d.xv, d.tv, {0}), Error);
}

TEST(Ridge, BadInputIsAnError) {
  const LinearData d = MakeLinear(0.5, 4);
  EXPECT_THROW(FitRidge(Eigen::MatrixXd(0, 6), Eigen::MatrixXd(0, 3), d.xv, d.tv), Error);
  EXPECT_THROW(FitRidge(d.x, d.t.topRows(10), d.xv, d.tv), Error);
  EXPECT_THROW(FitRidge(d.x, d.t, d.xv.leftCols(5), d.tv), Error);
  Eigen::MatrixXd bad = d.x;
  bad(3, 2) = std::nan("");
  EXPECT_THROW(FitRidge(bad, d.t, d.xv, d.tv), Error);
  const LinearMap m = FitRidge(d.x, d.t, d.xv, d.tv);
  EXPECT_THROW(m.Apply(d.x.leftCols(5)), Error);
}

}  // namespace
}  // namespace grasptune
