#pragma once
// Image sets with known low-rank structure for the feature tests.
#include <Eigen/Core>
#include <cmath>
#include <algorithm>
#include <random>

#include "features/feature_extractor.h"
#include "nn/random.h"
#include "util/linalg.h"

namespace grasptune::testing {

// n images of p pixels: mean + sum_k s_k a_nk v_k + noise, with orthonormal
// v_k and decreasing s_k, pixels around 0.5.
inline RowMatrixXf LowRankImages(int n, int p, int rank, double noise, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd v(p, rank);
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = Normal(rng);
  v = OrthonormalColumns(v);
  RowMatrixXf x(n, p);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd img = Eigen::VectorXd::Constant(p, 0.5);
    for (int k = 0; k < rank; ++k) img += (3.0 / (1 + k)) * Normal(rng) * v.col(k);
    for (int j = 0; j < p; ++j) img[j] += noise * Normal(rng);
    x.row(i) = img.transpose().cast<float>();
  }
  return x;
}

// x rounded to 8-bit levels k * (1 / 255), k = 0..255 (as images made from
// bytes are).
inline RowMatrixXf EightBit(const RowMatrixXf& x) {
  return x.unaryExpr([](float v) {
    return float(int(std::min(std::max(v, 0.0f), 1.0f) * 255.0f + 0.5f)) * (1.0f / 255.0f);
  });
}

// Largest principal angle (degrees) between the row spaces of a and b.
inline double LargestPrincipalAngleDeg(const Eigen::MatrixXd& a_rows, const Eigen::MatrixXd& b_rows) {
  const Eigen::MatrixXd qa = OrthonormalColumns(a_rows.transpose());
  const Eigen::MatrixXd qb = OrthonormalColumns(b_rows.transpose());
  // The cosines of the principal angles are the singular values of qa'qb:
  // the square roots of the eigenvalues of (qa'qb)'(qa'qb).
  const Eigen::MatrixXd c = qa.transpose() * qb;
  const double smallest_squared = SymmetricEigenpairs(c.transpose() * c).values.minCoeff();
  const double smallest = std::sqrt(std::clamp(smallest_squared, 0.0, 1.0));
  return std::acos(smallest) * 180.0 / M_PI;
}

}  // namespace grasptune::testing
