#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nn/mlp.h"
#include "nn/mlp_core.h"
#include "test_problems.h"
#include "util/error.h"

namespace grasptune {
namespace {

TEST(Mlp, LearnsTheBranchAverageOfBishopsProblem) {
  Eigen::MatrixXd x, t;
  testing::BishopData(600, 1, &x, &t);
  Mlp mlp({1, 6, 1});
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options.max_iterations = 400;
  o.seed = 3;
  TrainMlp(mlp, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o);
  // Least squares learns the conditional mean: near x = 0.5 the three
  // branches average to about 0.5, far from the lower or upper branch.
  Eigen::MatrixXd q(1, 1);
  q << 0.5;
  const double y = mlp.Predict(q)(0, 0);
  std::vector<double> b = testing::BishopBranches(0.5);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(y, (b[0] + b[1] + b[2]) / 3, 0.08);
  EXPECT_GT(std::abs(y - b[0]), 0.15);
  EXPECT_GT(std::abs(y - b[2]), 0.15);
}

TEST(Mlp, FitsASmoothFunction) {
  std::mt19937_64 rng(2);
  Eigen::MatrixXd x(200, 2), t(200, 1);
  for (int i = 0; i < 200; ++i) {
    x(i, 0) = Uniform(rng, -1, 1);
    x(i, 1) = Uniform(rng, -1, 1);
    t(i, 0) = std::sin(2 * x(i, 0)) + x(i, 1) * x(i, 1);
  }
  Mlp mlp({2, 8, 1});
  TrainOptions o;
  o.optimizer_options.max_iterations = 1000;
  TrainingSummary s = TrainMlp(mlp, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o);
  EXPECT_LT(MlpMeanSquaredError(mlp, x, t), 1e-3) << s.BriefReport();
}

TEST(Mlp, SameSeedSameBytesAndRestartsPickTheBest) {
  Eigen::MatrixXd x, t, xv, tv;
  testing::BishopData(150, 4, &t, &x);  // the easy (functional) direction
  testing::BishopData(50, 5, &tv, &xv);
  TrainOptions o;
  o.restarts = 3;
  o.optimizer_options.max_iterations = 60;
  Mlp a({1, 4, 1}), b({1, 4, 1});
  TrainingSummary sa = TrainMlp(a, x, t, xv, tv, o);
  TrainingSummary sb = TrainMlp(b, x, t, xv, tv, o);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_EQ(sa.best_validation_loss, sb.best_validation_loss);
  EXPECT_EQ(sa.restarts, 3);
  // Restart 0 of a 3-restart run is the single run from the same seed, so
  // the kept restart can only be at least as good.
  TrainOptions one = o;
  one.restarts = 1;
  Mlp c({1, 4, 1});
  EXPECT_LE(sa.best_validation_loss, TrainMlp(c, x, t, xv, tv, one).best_validation_loss);
}

TEST(Mlp, SaveLoadRoundTrip) {
  Eigen::MatrixXd x, t;
  testing::BishopData(100, 6, &t, &x);
  Mlp mlp({1, 5, 1});
  TrainOptions o;
  o.optimizer_options.max_iterations = 20;
  TrainMlp(mlp, x, t, Eigen::MatrixXd(), Eigen::MatrixXd(), o);
  ArchiveWriter w("test");
  mlp.Save(w);
  const std::string bytes = w.Bytes();
  ArchiveReader r(bytes, "test", "mem");
  Mlp back = Mlp::Load(r);
  EXPECT_EQ(back.layer_sizes(), mlp.layer_sizes());
  EXPECT_EQ(back.parameters(), mlp.parameters());
  EXPECT_EQ(back.Predict(x), mlp.Predict(x));
  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 1;
  EXPECT_THROW({ ArchiveReader c(corrupt, "test", "mem"); Mlp::Load(c); }, Error);
  EXPECT_THROW({ ArchiveReader c(bytes.substr(0, bytes.size() - 9), "test", "mem"); Mlp::Load(c); }, Error);
}

TEST(Mlp, VectorisedTanhMatchesStdTanh) {
  Eigen::MatrixXd a(3, 4001);
  for (int i = 0; i < a.cols(); ++i)
    for (int r = 0; r < 3; ++r) a(r, i) = (i - 2000) * (r == 0 ? 1e-3 : r == 1 ? 1e-2 : 0.5);  // to +-1000
  Eigen::MatrixXd t = a;
  TanhInPlace(t);
  double worst = 0;
  for (int i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(t.data()[i] - std::tanh(a.data()[i])));
  EXPECT_LE(worst, 4e-16);
  EXPECT_EQ(t(0, 2000), 0.0);  // tanh(0) exactly
  Eigen::MatrixXd special(1, 4);
  special << std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), 800.0;
  TanhInPlace(special);
  EXPECT_EQ(special(0, 0), 1.0);
  EXPECT_EQ(special(0, 1), -1.0);
  EXPECT_TRUE(std::isnan(special(0, 2)));  // a diverged network stays visible
  EXPECT_EQ(special(0, 3), 1.0);
}

TEST(Mlp, BadInputIsAnError) {
  Mlp mlp({2, 3, 1});
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(5, 2), t = Eigen::MatrixXd::Zero(5, 1);
  TrainOptions o;
  EXPECT_THROW(TrainMlp(mlp, Eigen::MatrixXd::Zero(5, 3), t, {}, {}, o), Error);
  EXPECT_THROW(TrainMlp(mlp, x, Eigen::MatrixXd::Zero(4, 1), {}, {}, o), Error);
  EXPECT_THROW(TrainMlp(mlp, Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 1), {}, {}, o), Error);
  Eigen::MatrixXd bad = x;
  bad(1, 1) = std::nan("");
  EXPECT_THROW(TrainMlp(mlp, bad, t, {}, {}, o), Error);
  EXPECT_THROW(mlp.Predict(x), Error);  // standardizers not fitted yet
  EXPECT_THROW(Mlp({3}), Error);
  EXPECT_THROW(Mlp({3, 0, 1}), Error);
  o.restarts = 0;
  EXPECT_THROW(TrainMlp(mlp, x, t, {}, {}, o), Error);
}

}  // namespace
}  // namespace grasptune
