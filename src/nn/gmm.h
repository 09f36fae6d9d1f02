#pragma once
// A spherical Gaussian mixture fitted by EM, seeded by k-means++. Used to
// start MDN output biases at a sensible density of the targets (Netlab's
// mdninit does the same), so training does not begin with collapsed kernels.
#include <Eigen/Core>
#include <random>

namespace grasptune {

struct SphericalGmm {
  Eigen::VectorXd priors;     // K, sum to 1
  Eigen::MatrixXd centres;    // K x D
  Eigen::VectorXd variances;  // K, per-dimension variance of each kernel
};

// data: N x D (N >= 1). Throws Error on empty or non-finite data or K < 1.
SphericalGmm FitSphericalGmm(const Eigen::MatrixXd& data, int kernels, int em_iterations,
                             std::mt19937_64& rng);

}  // namespace grasptune
