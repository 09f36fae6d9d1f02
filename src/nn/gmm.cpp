#include "nn/gmm.h"

#include <algorithm>
#include <cmath>

#include "nn/random.h"
#include "util/error.h"

namespace grasptune {
namespace {

constexpr double kVarianceFloor = 1e-6, kPriorFloor = 1e-6;

// k-means++ (Arthur & Vassilvitskii 2007): each new centre drawn with
// probability proportional to the squared distance to the nearest centre.
Eigen::MatrixXd KMeansPlusPlus(const Eigen::MatrixXd& data, int k, std::mt19937_64& rng) {
  const int n = int(data.rows());
  Eigen::MatrixXd centres(k, data.cols());
  centres.row(0) = data.row(UniformIndex(rng, n));
  Eigen::VectorXd d2 = (data.rowwise() - centres.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double total = d2.sum();
    int pick = UniformIndex(rng, n);
    if (total > 0) {
      double u = Uniform01(rng) * total, acc = 0;
      pick = n - 1;
      for (int i = 0; i < n; ++i) {
        acc += d2[i];
        if (u < acc) { pick = i; break; }
      }
    }
    centres.row(c) = data.row(pick);
    d2 = d2.cwiseMin((data.rowwise() - centres.row(c)).rowwise().squaredNorm());
  }
  return centres;
}

// N x K squared distances from every sample to every centre.
Eigen::MatrixXd SquaredDistances(const Eigen::MatrixXd& data, const Eigen::MatrixXd& centres) {
  Eigen::MatrixXd d = (-2.0 * data * centres.transpose()).rowwise() + centres.rowwise().squaredNorm().transpose();
  d.colwise() += data.rowwise().squaredNorm();
  return d.cwiseMax(0.0);
}

}  // namespace

SphericalGmm FitSphericalGmm(const Eigen::MatrixXd& data, int kernels, int em_iterations,
                             std::mt19937_64& rng) {
  if (kernels < 1) Fail("Gaussian mixture needs at least one kernel (got {})", kernels);
  if (data.rows() == 0 || data.cols() == 0) Fail("Gaussian mixture: no data to fit");
  if (!data.allFinite()) Fail("Gaussian mixture: data contain non-finite values");
  const int n = int(data.rows()), dim = int(data.cols()), k = kernels;
  SphericalGmm g;
  g.centres = KMeansPlusPlus(data, k, rng);
  // Start widths and priors from the hard nearest-centre partition.
  {
    Eigen::MatrixXd d = SquaredDistances(data, g.centres);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(k), count = Eigen::VectorXd::Zero(k);
    for (int i = 0; i < n; ++i) {
      Eigen::Index j;
      d.row(i).minCoeff(&j);
      sum[j] += d(i, j);
      count[j] += 1;
    }
    const double global = std::max(d.rowwise().minCoeff().mean() / dim, kVarianceFloor);
    g.variances.resize(k);
    g.priors.resize(k);
    for (int j = 0; j < k; ++j) {
      g.variances[j] = count[j] > 1 && sum[j] > 0 ? std::max(sum[j] / (count[j] * dim), kVarianceFloor) : global;
      g.priors[j] = std::max(count[j] / n, kPriorFloor);
    }
    g.priors /= g.priors.sum();
  }
  const double log2pi = std::log(2 * M_PI);
  for (int it = 0; it < em_iterations; ++it) {
    // E step in log space: 16-dimensional densities underflow otherwise.
    Eigen::MatrixXd logr = SquaredDistances(data, g.centres);
    for (int j = 0; j < k; ++j) {
      logr.col(j) = (-0.5 / g.variances[j]) * logr.col(j).array() +
                    (std::log(g.priors[j]) - 0.5 * dim * (log2pi + std::log(g.variances[j])));
    }
    Eigen::VectorXd m = logr.rowwise().maxCoeff();
    Eigen::MatrixXd r = (logr.colwise() - m).array().exp();
    r.array().colwise() /= r.rowwise().sum().array();
    // M step.
    Eigen::VectorXd nk = r.colwise().sum().transpose();
    for (int j = 0; j < k; ++j) {
      if (nk[j] < 1e-10) {  // an empty kernel restarts at a random sample
        g.centres.row(j) = data.row(UniformIndex(rng, n));
        continue;
      }
      g.centres.row(j) = (r.col(j).transpose() * data) / nk[j];
    }
    Eigen::MatrixXd d = SquaredDistances(data, g.centres);
    for (int j = 0; j < k; ++j) {
      const double var = nk[j] < 1e-10 ? g.variances[j] : r.col(j).dot(d.col(j)) / (nk[j] * dim);
      g.variances[j] = std::max(var, kVarianceFloor);
      g.priors[j] = std::max(nk[j] / n, kPriorFloor);
    }
    g.priors /= g.priors.sum();
  }
  return g;
}

}  // namespace grasptune
