#include "experiments/baseline.h"

#include <gtest/gtest.h>

#include <random>

#include "pose/angles.h"
#include "util/error.h"

namespace grasptune {
namespace {

Eigen::MatrixXd Random(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = n(rng);
  return m;
}

// RMS of the paper: sum ||t - t_hat||^2 / sum ||t - t_bar||^2.
double Rms(const Eigen::MatrixXd& est, const Eigen::MatrixXd& t) {
  const Eigen::RowVectorXd mean = t.colwise().mean();
  return (est - t).squaredNorm() / (t.rowwise() - mean).squaredNorm();
}

TEST(Baselines, RegistryKnowsEveryMethod) {
  const std::vector<std::string> want{"soft",   "sequence",   "fallback", "blend", "peak",
                                      "oracle", "global-mdn", "ridge",    "knn",   "mean-pose"};
  EXPECT_EQ(BaselineNames(), want);
  for (const auto& n : want) EXPECT_EQ(MakeBaseline(n)->name(), n);
  EXPECT_THROW(MakeBaseline("svm"), Error);
}

TEST(Baselines, MeanPoseHasRmsOneOnItsOwnTrainingSet) {
  std::mt19937_64 rng(1);
  BaselineFitData d;
  d.x_train = Random(50, 4, rng);
  d.t_train = Random(50, kNumAngles, rng) * 10;
  auto m = MakeBaseline("mean-pose");
  m->Fit(d);
  BaselineTestData test;
  test.x = d.x_train;
  const BaselineOutput out = m->Predict(test);
  EXPECT_TRUE(out.selected.empty());
  EXPECT_NEAR(Rms(out.angles, d.t_train), 1.0, 1e-12);
}

TEST(Baselines, RidgeRecoversALinearMap) {
  std::mt19937_64 rng(2);
  const Eigen::MatrixXd a = Random(6, kNumAngles, rng);
  const Eigen::RowVectorXd b = Random(1, kNumAngles, rng);
  auto map = [&](const Eigen::MatrixXd& x) -> Eigen::MatrixXd { return (x * a).rowwise() + b; };
  BaselineFitData d;
  d.x_train = Random(200, 6, rng);
  d.t_train = map(d.x_train);
  d.x_val = Random(50, 6, rng);
  d.t_val = map(d.x_val);
  auto m = MakeBaseline("ridge");
  m->Fit(d);
  BaselineTestData test;
  test.x = Random(30, 6, rng);
  EXPECT_LT((m->Predict(test).angles - map(test.x)).cwiseAbs().maxCoeff(), 1e-8) << m->Describe();
}

TEST(Baselines, RidgeChoosesShrinkageOnNoisyData) {
  // Few noisy frames, many useless inputs: validation prefers lambda > 0.
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd a = Random(20, kNumAngles, rng) * 0.1;
  BaselineFitData d;
  d.x_train = Random(25, 20, rng);
  d.t_train = d.x_train * a + Random(25, kNumAngles, rng) * 3;
  d.x_val = Random(200, 20, rng);
  d.t_val = d.x_val * a + Random(200, kNumAngles, rng) * 3;
  auto m = MakeBaseline("ridge");
  m->Fit(d);
  EXPECT_EQ(m->Describe().find("lambda 0 "), std::string::npos) << m->Describe();
}

TEST(Baselines, KnnWithKOneReproducesTrainingTargets) {
  std::mt19937_64 rng(4);
  BaselineFitData d;
  d.x_train = Random(80, 5, rng);
  d.t_train = Random(80, kNumAngles, rng);
  d.x_val = d.x_train;  // validation on the training frames: k = 1 is exact
  d.t_val = d.t_train;
  auto m = MakeBaseline("knn");
  m->Fit(d);
  EXPECT_NE(m->Describe().find("k 1 "), std::string::npos) << m->Describe();
  BaselineTestData test;
  test.x = d.x_train;
  EXPECT_EQ(m->Predict(test).angles, d.t_train);
}

TEST(Baselines, KnnAveragesTheNearestFrames) {
  BaselineFitData d;
  d.x_train = Eigen::MatrixXd(4, 1);
  d.x_train << 0, 1, 10, 11;
  d.t_train = Eigen::MatrixXd::Zero(4, kNumAngles);
  d.t_train.col(0) << 0, 2, 100, 102;
  // Validation points between pairs: k = 2 is exact there.
  d.x_val = Eigen::MatrixXd(2, 1);
  d.x_val << 0.5, 10.5;
  d.t_val = Eigen::MatrixXd::Zero(2, kNumAngles);
  d.t_val.col(0) << 1, 101;
  auto m = MakeBaseline("knn");
  m->Fit(d);
  BaselineTestData test;
  test.x = Eigen::MatrixXd(1, 1);
  test.x << 10.2;
  EXPECT_DOUBLE_EQ(m->Predict(test).angles(0, 0), 101.0) << m->Describe();
}

TEST(Baselines, BankMethodsNeedABank) {
  BaselineFitData d;
  d.x_val = Eigen::MatrixXd::Zero(2, 3);
  d.t_val = Eigen::MatrixXd::Zero(2, kNumAngles);
  EXPECT_THROW(MakeBaseline("oracle")->Fit(d), Error);
  EXPECT_THROW(MakeBaseline("soft")->Fit(d), Error);
  EXPECT_THROW(MakeBaseline("sequence")->Fit(d), Error);
  EXPECT_THROW(MakeBaseline("fallback")->Fit(d), Error);
  EXPECT_THROW(MakeBaseline("global-mdn")->Fit(d), Error);
}

}  // namespace
}  // namespace grasptune
