#include "util/linalg.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>
#include <random>

namespace grasptune {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return g(rng); });
}

TEST(OrthonormalColumns, OrthonormalAndSpanningTheColumns) {
  const Eigen::MatrixXd a = RandomMatrix(40, 7, 1);
  const Eigen::MatrixXd q = OrthonormalColumns(a);
  ASSERT_EQ(q.rows(), 40);
  ASSERT_EQ(q.cols(), 7);
  EXPECT_LT((q.transpose() * q - Eigen::MatrixXd::Identity(7, 7)).norm(), 1e-13);
  // a lies in the span of q: projecting onto it changes nothing.
  EXPECT_LT((q * (q.transpose() * a) - a).norm(), 1e-12 * a.norm());
  // A square matrix gives an orthogonal one.
  const Eigen::MatrixXd s = OrthonormalColumns(RandomMatrix(9, 9, 2));
  EXPECT_LT((s * s.transpose() - Eigen::MatrixXd::Identity(9, 9)).norm(), 1e-13);
}

TEST(SymmetricEigenpairs, KnownSpectrumAscendingAndReconstructing) {
  const Eigen::MatrixXd q = OrthonormalColumns(RandomMatrix(12, 12, 3));
  Eigen::VectorXd lambda(12);
  for (int i = 0; i < 12; ++i) lambda[i] = 3.0 - 0.5 * i;  // descending, some negative
  const Eigen::MatrixXd s = q * lambda.asDiagonal() * q.transpose();
  const SymmetricEigen e = SymmetricEigenpairs(s);
  ASSERT_TRUE(e.converged);
  ASSERT_EQ(e.values.size(), 12);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(e.values[i], lambda[11 - i], 1e-12) << i;
  EXPECT_LT((e.vectors.transpose() * e.vectors - Eigen::MatrixXd::Identity(12, 12)).norm(), 1e-12);
  EXPECT_LT((e.vectors * e.values.asDiagonal() * e.vectors.transpose() - s).norm(), 1e-12);
}

TEST(SymmetricEigenpairs, ReadsOnlyTheLowerTriangle) {
  Eigen::MatrixXd s = RandomMatrix(6, 6, 4);
  s = (s + s.transpose()).eval();
  Eigen::MatrixXd upper_garbage = s;
  for (int c = 1; c < 6; ++c)
    for (int r = 0; r < c; ++r) upper_garbage(r, c) = 1e6;
  EXPECT_EQ(SymmetricEigenpairs(upper_garbage).values, SymmetricEigenpairs(s).values);
}

TEST(SymmetricEigenpairs, NotANumberIsNotConverged) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Identity(4, 4);
  s(2, 1) = s(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SymmetricEigenpairs(s).converged);
}

}  // namespace
}  // namespace grasptune
