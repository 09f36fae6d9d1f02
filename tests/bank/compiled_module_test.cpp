#include "bank/compiled_module.h"

#include <gtest/gtest.h>

#include <random>

#include "random_module.h"
#include "util/error.h"

namespace grasptune {
namespace {

using testing::RandomModule;

// The float evaluator's poses and errors against reference candidates t (on
// the float-rounded inputs xr) and the forward model applied to them.
void ExpectSameAsReference(const RowMatrixF& poses, const std::vector<float>& err, const Eigen::MatrixXd& xr,
                           const Eigen::MatrixXd& t, const Mlp& forward) {
  const Eigen::MatrixXd back = forward.Predict(t);
  for (int i = 0; i < int(xr.rows()); ++i) {
    for (int j = 0; j < kNumAngles; ++j) EXPECT_NEAR(poses(i, j), t(i, j), 1e-3 * (1 + std::abs(t(i, j)))) << i;
    const double e = (xr.row(i) - back.row(i)).squaredNorm();
    EXPECT_NEAR(err[i], e, 1e-3 * (1 + e)) << i;
  }
}

TEST(CompiledModule, MatchesReferenceNetworks) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  const int d = 30, n = 40;
  Module m = RandomModule(d, 9, 10, 7, rng);
  CompiledModule c(m);
  Eigen::MatrixXd x = Eigen::MatrixXd::NullaryExpr(n, d, [&] { return 3 + 2 * g(rng); });
  RowMatrixF xf = x.cast<float>();
  RowMatrixF poses(n, kNumAngles);
  std::vector<float> err(n);
  ModuleScratch s;
  c.Evaluate(xf.data(), n, poses.data(), kNumAngles, err.data(), 1, s);

  // Reference: inverse on the same float-rounded inputs, forward on the candidate.
  Eigen::MatrixXd xr = xf.cast<double>();
  Eigen::MatrixXd t = m.inverse.PredictMostProbable(xr);
  ExpectSameAsReference(poses, err, xr, t, m.forward);
}

TEST(CompiledModule, LinearSkipPathMatchesModuleCandidates) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0, 1);
  const int d = 30, n = 40;
  Module m = RandomModule(d, 7, 4, 5, rng);
  m.skip.x_mean = Eigen::RowVectorXd::NullaryExpr(d, [&] { return 3 + g(rng); });
  m.skip.t_mean = Eigen::RowVectorXd::NullaryExpr(kNumAngles, [&] { return 30 * g(rng); });
  m.skip.w = Eigen::MatrixXd::NullaryExpr(d, kNumAngles, [&] { return 5 * g(rng); });
  CompiledModule c(m);
  Eigen::MatrixXd x = Eigen::MatrixXd::NullaryExpr(n, d, [&] { return 3 + 2 * g(rng); });
  RowMatrixF xf = x.cast<float>();
  RowMatrixF poses(n, kNumAngles);
  std::vector<float> err(n);
  ModuleScratch s;
  c.Evaluate(xf.data(), n, poses.data(), kNumAngles, err.data(), 1, s);
  const Eigen::MatrixXd xr = xf.cast<double>();
  const Eigen::MatrixXd t = ModuleCandidates(m, xr);
  const Eigen::MatrixXd mdn_only = m.inverse.PredictMostProbable(xr);
  ASSERT_GT((t - mdn_only).norm(), 10.0);  // the skip path changes the candidates
  ExpectSameAsReference(poses, err, xr, t, m.forward);
  // A pose range narrower than the candidates: every angle clamped into it,
  // the same in both evaluators.
  m.pose_min = t.colwise().mean().array() - 5;
  m.pose_max = t.colwise().mean().array() + 5;
  CompiledModule clamped(m);
  clamped.Evaluate(xf.data(), n, poses.data(), kNumAngles, err.data(), 1, s);
  const Eigen::MatrixXd tc = ModuleCandidates(m, xr);
  int at_bound = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < kNumAngles; ++j) {
      EXPECT_GE(tc(i, j), m.pose_min[j]);
      EXPECT_LE(tc(i, j), m.pose_max[j]);
      at_bound += tc(i, j) == m.pose_min[j] || tc(i, j) == m.pose_max[j];
      EXPECT_NEAR(poses(i, j), tc(i, j), 1e-3 * (1 + std::abs(tc(i, j)))) << i;
    }
  EXPECT_GT(at_bound, n);  // the clamp did act
  m.pose_min.resize(0);
  m.pose_max.resize(0);
  m.skip.w.resize(d - 1, kNumAngles);  // a skip path for other features
  m.skip.w.setZero();
  m.skip.x_mean.setZero(d - 1);
  EXPECT_THROW(CompiledModule{m}, Error);
}

TEST(CompiledModule, RejectsMismatchedNetworks) {
  std::mt19937_64 rng(1);
  Module m = RandomModule(30, 5, 3, 5, rng);
  m.forward = Mlp({kNumAngles, 5, 20});  // produces 20 features, the MDN reads 30
  m.forward.InitRandom(rng);
  EXPECT_THROW(CompiledModule{m}, Error);
  Module untrained;
  untrained.inverse = Mdn(30, 5, 3, kNumAngles);
  untrained.forward = Mlp({kNumAngles, 5, 30});
  EXPECT_THROW(CompiledModule{untrained}, Error);
}

}  // namespace
}  // namespace grasptune
