#include "features/top_eigen.h"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <type_traits>

#include "nn/random.h"
#include "nn/single_thread.h"
#include "util/error.h"
#include "util/linalg.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

// z = s q with s cut in fixed blocks of rows, one block per work item on one
// thread: every entry of z has the same arithmetic whatever the thread count.
// In the scalar of s (double, or float with q rounded to float).
template <class Matrix>
void SymmetricTimes(const Matrix& s, const Eigen::MatrixXd& q, Eigen::MatrixXd& z, int threads) {
  using Scalar = typename Matrix::Scalar;
  using Block = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  constexpr Eigen::Index kRows = 128;
  const Eigen::Index m = s.rows();
  const Block qs = q.template cast<Scalar>();
  z.resize(m, q.cols());
  ParallelFor((m + kRows - 1) / kRows, threads, [&](long b) {
    SingleThreadedEigen single_threaded;
    const Eigen::Index r0 = b * kRows, rows = std::min(kRows, m - r0);
    // s is symmetric: its rows are its columns, which are contiguous.
    if constexpr (std::is_same_v<Scalar, double>) {
      z.middleRows(r0, rows).noalias() = s.middleCols(r0, rows).transpose() * qs;
    } else {
      const Block part = s.middleCols(r0, rows).transpose() * qs;
      z.middleRows(r0, rows) = part.template cast<double>();
    }
  });
}

}  // namespace

TopEigen TopEigenpairs(const Eigen::MatrixXd& s, int count, std::mt19937_64& rng,
                       const TopEigenOptions& options) {
  const int m = int(s.rows());
  GT_CHECK(s.cols() == m && count >= 1 && count <= m);
  TopEigen out;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  SingleThreadedEigen single_threaded;  // only SymmetricTimes shares work, in fixed blocks
  if (m <= options.full_decomposition_limit) {
    const SymmetricEigen es = SymmetricEigenpairs(s);
    if (!es.converged) Fail("eigen-decomposition did not converge ({}x{} matrix)", m, m);
    out.values = es.values.tail(count).reverse();
    out.vectors = es.vectors.rightCols(count).rowwise().reverse();
    return out;
  }
  if (options.max_iterations < 1 || options.oversampling < 0 || !(options.tolerance > 0) ||
      !(options.float_until >= 0))
    Fail("top eigenpairs: invalid options (max_iterations {}, oversampling {}, tolerance {}, float_until {})",
         options.max_iterations, options.oversampling, options.tolerance, options.float_until);
  const int b = std::min(m, count + options.oversampling);
  Eigen::MatrixXd q(m, b);
  for (Eigen::Index i = 0; i < q.size(); ++i) q.data()[i] = Normal(rng);
  // The float phase: S rounded to float, until the residual is below
  // float_until (float products carry about 7 digits); then double.
  bool in_float = options.float_until > 0;
  double float_residual = std::numeric_limits<double>::infinity();
  Eigen::MatrixXf s_float;
  if (in_float) s_float = s.cast<float>();
  auto times = [&](const Eigen::MatrixXd& from, Eigen::MatrixXd& to) {
    if (in_float)
      SymmetricTimes(s_float, from, to, threads);
    else
      SymmetricTimes(s, from, to, threads);
  };
  Eigen::MatrixXd z(m, b);
  times(q, z);
  q = OrthonormalColumns(z);
  out.converged = false;
  for (int it = 1; it <= options.max_iterations; ++it) {
    times(q, z);
    Eigen::MatrixXd small = q.transpose() * z;
    const SymmetricEigen es = SymmetricEigenpairs(0.5 * (small + small.transpose()));
    Eigen::MatrixXd v = es.vectors.rightCols(count).rowwise().reverse();
    Eigen::VectorXd theta = es.values.tail(count).reverse();
    out.vectors = q * v;
    out.values = theta;
    out.iterations = it;
    Eigen::MatrixXd residual = z * v - out.vectors * theta.asDiagonal();
    const double worst = residual.colwise().norm().maxCoeff(), scale = std::max(theta[0], 1e-300);
    out.residual = worst / scale;
    if (in_float) {
      // To double once float_until is reached, or as soon as the residual
      // stops falling fast (float's rounding floor, which depends on the
      // matrix, may lie above float_until).
      if (worst <= options.float_until * scale || !(worst < 0.5 * float_residual)) {
        in_float = false;
        s_float = Eigen::MatrixXf();
      }
      float_residual = worst;
    } else if (worst <= options.tolerance * scale) {
      out.converged = true;
      break;
    }
    q = OrthonormalColumns(z);
  }
  return out;
}

}  // namespace grasptune
