#pragma once
// The largest eigenpairs of a symmetric positive semi-definite matrix: a full
// decomposition for small matrices, block subspace iteration with
// Rayleigh-Ritz (a randomized range finder refined to convergence) for large
// ones, where a full decomposition costs O(m^3) for the few pairs PCA needs.
#include <Eigen/Core>
#include <random>

namespace grasptune {

struct TopEigen {
  Eigen::VectorXd values;   // count, descending
  Eigen::MatrixXd vectors;  // m x count, orthonormal columns
  int iterations = 0;       // subspace iterations (0: full decomposition)
  // False when the subspace iteration stopped at max_iterations with a
  // residual above the tolerance: the pairs are then only approximate.
  // TopEigenpairs does not throw for this; the caller decides (Pca::Fit
  // turns it into an Error).
  bool converged = true;
  double residual = 0;  // worst ||S v - l v|| / max(l_1, 1e-300) of the last iteration
};

struct TopEigenOptions {
  int full_decomposition_limit = 1000;  // m up to this: exact dense solver
  // Extra block columns beyond count. A block twice the count (for PCA's
  // 30) needs fewer iterations where the spectrum decays: 6 instead of 17
  // for BM_PcaFit's images, at 1.5 times the work per iteration.
  int oversampling = 30;
  int max_iterations = 300;
  double tolerance = 1e-9;  // residual ||S v - l v|| relative to the largest l
  // Products with S in float (twice as fast) until the residual is below
  // this or stops halving per iteration, then in double to the tolerance
  // (0: double throughout).
  double float_until = 1e-5;
  // Threads for the products with S (0: omp_get_max_threads()). S is cut in
  // fixed row blocks, each multiplied by one thread, so the result does not
  // depend on this.
  int threads = 0;
};

TopEigen TopEigenpairs(const Eigen::MatrixXd& s, int count, std::mt19937_64& rng,
                       const TopEigenOptions& options = {});

}  // namespace grasptune
