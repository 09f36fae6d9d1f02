#include "nn/mdn_core.h"

#include <cmath>

namespace grasptune {

void MdnForward(int inputs, int hidden, const MdnShape& shape, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& z,
                MlpActivations* act) {
  MlpForward({inputs, hidden, shape.rows()}, w, z, act);
}

Eigen::MatrixXd MdnPriors(const MdnShape& s, const Eigen::MatrixXd& y) {
  Eigen::ArrayXXd logits = y.topRows(s.kernels).array();
  Eigen::ArrayXXd e = (logits.rowwise() - logits.colwise().maxCoeff()).exp();
  return (e.rowwise() / e.colwise().sum()).matrix();
}

Eigen::MatrixXd MdnSigmas(const MdnShape& s, const Eigen::MatrixXd& y) {
  return (y.middleRows(s.kernels, s.kernels).array().exp() + s.sigma_floor).matrix();
}

namespace {
// Scratch arrays (K x N) of one evaluation, kept per thread so that repeated
// evaluations of the same size allocate nothing.
struct MdnScratch {
  Eigen::ArrayXXd shifted, c, e_a, sigma, inv_var, r2, a, post;
  Eigen::Array<double, 1, Eigen::Dynamic> amax, total;
};
}  // namespace

double MdnOutputLoss(const MdnShape& s, const Eigen::MatrixXd& y, const Eigen::Ref<const Eigen::MatrixXd>& t,
                     Eigen::MatrixXd* dy) {
  const int k = s.kernels, dof = s.outputs;
  const Eigen::Index n = y.cols();
  // Two sets: the blocks of a blocked loss alternate between two sizes.
  thread_local MdnScratch scratch[2];
  thread_local Eigen::Index scratch_n[2] = {-1, -1};
  const int slot = scratch_n[0] == n || scratch_n[0] < 0 ? 0 : 1;
  scratch_n[slot] = n;
  MdnScratch& w = scratch[slot];
  // Softmax in log form: log c = logits - logsumexp(logits).
  w.amax = y.topRows(k).array().colwise().maxCoeff();
  w.shifted = y.topRows(k).array().rowwise() - w.amax;
  w.c = w.shifted.exp();
  w.total = w.c.colwise().sum();
  w.c.rowwise() /= w.total;
  w.a = w.shifted.rowwise() - w.total.log();  // log c
  // sigma = floor + exp(a): smooth, and d sigma / d a = sigma - floor.
  w.e_a = y.middleRows(k, k).array().exp();
  w.sigma = w.e_a + s.sigma_floor;
  w.inv_var = w.sigma.square().inverse();
  w.r2.resize(k, n);
  for (int j = 0; j < k; ++j)
    w.r2.row(j) = (y.middleRows(2 * k + j * dof, dof) - t).colwise().squaredNorm().array();
  // log(c_j phi_j), the Gaussian normalisation included so values are true NLLs.
  const double log_norm = 0.5 * dof * std::log(2 * M_PI);
  w.a -= dof * w.sigma.log() + log_norm + 0.5 * w.r2 * w.inv_var;
  w.amax = w.a.colwise().maxCoeff();
  w.post = (w.a.rowwise() - w.amax).exp();
  w.total = w.post.colwise().sum();
  const double loss = -(w.amax + w.total.log()).sum();
  if (!dy) return loss;
  w.post.rowwise() /= w.total;  // posterior responsibilities pi_j
  dy->resize(y.rows(), n);
  dy->topRows(k) = (w.c - w.post).matrix();
  dy->middleRows(k, k) = (w.post * (dof - w.r2 * w.inv_var) * w.e_a / w.sigma).matrix();
  w.post *= w.inv_var;
  for (int j = 0; j < k; ++j)
    dy->middleRows(2 * k + j * dof, dof) =
        ((y.middleRows(2 * k + j * dof, dof) - t).array().rowwise() * w.post.row(j)).matrix();
  return loss;
}

Eigen::MatrixXd MdnMostProbableMeans(const MdnShape& shape, const Eigen::MatrixXd& y) {
  Eigen::MatrixXd z(shape.outputs, y.cols());
  for (Eigen::Index n = 0; n < y.cols(); ++n) {
    const int best = MostProbableKernel(y.col(n).data() + shape.logit_row(0), shape.kernels);
    z.col(n) = y.col(n).segment(shape.mean_row(best), shape.outputs);
  }
  return z;
}

}  // namespace grasptune
