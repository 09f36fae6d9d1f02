#include "nn/linear_map.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "util/error.h"
#include "util/linalg.h"

namespace grasptune {

Eigen::MatrixXd LinearMap::Apply(const Eigen::MatrixXd& x) const {
  if (empty()) Fail("linear map: not fitted");
  if (x.cols() != w.rows()) Fail("linear map: inputs have {} columns, the map expects {}", x.cols(), w.rows());
  return ((x.rowwise() - x_mean) * w).rowwise() + t_mean;
}

void LinearMap::Save(ArchiveWriter& out, const std::string& prefix) const {
  out.MatrixD(prefix + ".x_mean", x_mean);
  out.MatrixD(prefix + ".t_mean", t_mean);
  out.MatrixD(prefix + ".w", w);
  out.F64(prefix + ".lambda", lambda);
  out.F64(prefix + ".factor", factor);
  out.F64(prefix + ".validation_mse", validation_mse);
}

void LinearMap::Load(ArchiveReader& in, const std::string& prefix) {
  Eigen::MatrixXd xm = in.MatrixD(prefix + ".x_mean"), tm = in.MatrixD(prefix + ".t_mean"),
                  m = in.MatrixD(prefix + ".w");
  const double l = in.F64(prefix + ".lambda"), f = in.F64(prefix + ".factor"), v = in.F64(prefix + ".validation_mse");
  if (m.size() == 0) {
    if (xm.size() || tm.size()) Fail("model file '{}': linear map '{}' has inconsistent shapes", in.source(), prefix);
    *this = LinearMap();
    return;
  }
  if (xm.rows() != 1 || tm.rows() != 1 || xm.cols() != m.rows() || tm.cols() != m.cols())
    Fail("model file '{}': linear map '{}' has inconsistent shapes", in.source(), prefix);
  if (!xm.allFinite() || !tm.allFinite() || !m.allFinite())
    Fail("model file '{}': linear map '{}' has non-finite values", in.source(), prefix);
  x_mean = xm;
  t_mean = tm;
  w = m;
  lambda = l;
  factor = f;
  validation_mse = v;
}

const std::vector<double>& DefaultRidgeFactors() {
  static const std::vector<double> f{0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1, 1, 3, 10};
  return f;
}

LinearMap FitRidge(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, const Eigen::MatrixXd& x_val,
                   const Eigen::MatrixXd& t_val, const std::vector<double>& factors) {
  if (factors.empty()) Fail("ridge: no penalty factors to try");
  if (x.rows() == 0 || x.rows() != t.rows()) Fail("ridge: {} input rows for {} target rows", x.rows(), t.rows());
  if (x_val.rows() != t_val.rows() || (x_val.rows() && (x_val.cols() != x.cols() || t_val.cols() != t.cols())))
    Fail("ridge: validation data of {}x{} inputs and {}x{} targets do not match the training data", x_val.rows(),
         x_val.cols(), t_val.rows(), t_val.cols());
  if (!x.allFinite() || !t.allFinite()) Fail("ridge: the training data are not finite");
  LinearMap best;
  best.x_mean = x.colwise().mean();
  best.t_mean = t.colwise().mean();
  const Eigen::MatrixXd xc = x.rowwise() - best.x_mean;
  const Eigen::MatrixXd tc = t.rowwise() - best.t_mean;
  const Eigen::MatrixXd xtx = xc.transpose() * xc, xtt = xc.transpose() * tc;
  const double scale = std::max(xtx.trace() / double(xtx.rows()), 1e-300);
  double best_err = INFINITY;
  LinearMap trial = best;
  for (double c : factors) {
    if (std::isinf(c)) {
      trial.w = Eigen::MatrixXd::Zero(xtt.rows(), xtt.cols());
    } else {
      Eigen::MatrixXd a = xtx;
      a.diagonal().array() += c * scale;
      // LDLT copes with the singular X'X of c = 0 when D > N (a pseudo-solution).
      trial.w = SolveSymmetric(a, xtt);
    }
    if (!trial.w.allFinite()) continue;
    const double err = x_val.rows() ? (trial.Apply(x_val) - t_val).rowwise().squaredNorm().mean() : 0;
    if (best.empty() || err < best_err) {
      best_err = err;
      best.w = trial.w;
      best.lambda = c * scale;
      best.factor = c;
      best.validation_mse = err;
      if (!x_val.rows()) break;
    }
  }
  if (best.empty()) Fail("ridge: every lambda gave a non-finite solution");
  return best;
}

LinearMap FitRidgeTowards(const LinearMap& prior, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                          const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                          const std::vector<double>& factors) {
  if (prior.empty()) Fail("ridge: the prior map is not fitted");
  if (x.rows() != t.rows() || t.cols() != prior.outputs())
    Fail("ridge: {}x{} targets for {} inputs and a prior with {} outputs", t.rows(), t.cols(), x.rows(),
         prior.outputs());
  const Eigen::MatrixXd r = t - prior.Apply(x);
  const Eigen::MatrixXd r_val = x_val.rows() ? Eigen::MatrixXd(t_val - prior.Apply(x_val)) : t_val;
  const LinearMap c = FitRidge(x, r, x_val, r_val, factors);
  // prior(x) + c(x) = (x - m0)(W0 + W1) + [t0 + t1 + (m0 - m1) W1].
  LinearMap out;
  out.x_mean = prior.x_mean;
  out.w = prior.w + c.w;
  out.t_mean = prior.t_mean + c.t_mean + (prior.x_mean - c.x_mean) * c.w;
  out.lambda = c.lambda;
  out.factor = c.factor;
  out.validation_mse = c.validation_mse;
  return out;
}

}  // namespace grasptune
