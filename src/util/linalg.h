#pragma once
// Dense linear algebra wanted by more than one stage and by the tests,
// compiled once here: each of Eigen's decompositions takes seconds to
// instantiate in every unit that names it.
#include <Eigen/Core>

namespace grasptune {

// Q of the thin Householder QR decomposition of a (m x n, m >= n): m x n with
// orthonormal columns that span the columns of a when a has full column rank.
Eigen::MatrixXd OrthonormalColumns(const Eigen::MatrixXd& a);

// Every eigenpair of the symmetric matrix s (Eigen's dense solver:
// tridiagonalisation, then implicit symmetric QR; only the lower triangle is
// read). values ascending, vectors the matching orthonormal columns.
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  bool converged = true;  // false: the QR iteration hit its limit, the pairs are unusable
};
SymmetricEigen SymmetricEigenpairs(const Eigen::MatrixXd& s);

// x with a x = b for a symmetric positive semidefinite a (n x n; Eigen's LDLT
// with pivoting, which also gives a pseudo-solution when a is singular).
Eigen::MatrixXd SolveSymmetric(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// The least-squares solution of a x = b (m x n, m >= n, full column rank;
// Householder QR).
Eigen::MatrixXd LeastSquaresSolution(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace grasptune
