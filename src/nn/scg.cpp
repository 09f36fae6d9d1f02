// Scaled conjugate gradients (Moller 1993, Neural Networks 6:525-533), in the
// form Netlab's scg uses: a finite-difference curvature estimate along the
// search direction, a trust scale beta adapted from the comparison ratio, and
// Polak-Ribiere directions restarted every num_parameters successful steps.
#include <algorithm>
#include <cmath>
#include <limits>

#include "nn/optimizers.h"
#include "nn/training_monitor.h"

namespace grasptune {
namespace {
constexpr double kSigma0 = 1e-4, kBetaMin = 1e-15, kBetaMax = 1e100;
}

TrainingSummary ScgOptimizer::Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                                       const DifferentiableFunction* validation,
                                       const OptimizerOptions& options) const {
  TrainingMonitor monitor(name(), f, validation, options, w);
  const Eigen::Index n = w.size();
  Eigen::VectorXd g(n), g_old(n), g_plus(n), g_new(n), w_new(n), w_plus(n);
  double f_old = f.EvaluateWithGradient(w, &g);
  double f_now = f_old;
  if (!std::isfinite(f_old) || !g.allFinite()) {  // nothing to descend from
    monitor.NumericalFailure(0);
    return monitor.Finish(w);
  }
  Eigen::VectorXd d = -g;
  bool success = true;
  Eigen::Index n_success = 0;
  double beta = 1.0, mu = 0, kappa = 0, theta = 0;
  for (int it = 1; it <= options.max_iterations; ++it) {
    if (success) {
      mu = d.dot(g);
      if (mu >= 0) {  // not a descent direction: fall back to steepest descent
        d = -g;
        mu = d.dot(g);
      }
      kappa = d.squaredNorm();
      if (kappa < std::numeric_limits<double>::epsilon()) {
        monitor.Converged(Termination::kGradientTolerance);
        break;
      }
      const double sigma = kSigma0 / std::sqrt(kappa);
      w_plus = w + sigma * d;
      f.EvaluateWithGradient(w_plus, &g_plus);
      if (!g_plus.allFinite()) {  // the curvature along d cannot be measured
        monitor.NumericalFailure(it);
        break;
      }
      theta = d.dot(g_plus - g) / sigma;
    }
    // Raise the curvature until the quadratic model is positive definite.
    double delta = theta + beta * kappa;
    if (delta <= 0) {
      delta = beta * kappa;
      beta -= theta / kappa;
    }
    const double alpha = -mu / delta;
    w_new = w + alpha * d;
    const double f_new = f.EvaluateWithGradient(w_new, &g_new);
    const double comparison = 2 * (f_new - f_old) / (alpha * mu);
    if (std::isfinite(f_new) && comparison >= 0 && !g_new.allFinite()) {
      // A finite, lower loss with a broken gradient: accepting it would make
      // every later direction NaN (and every step fail), rejecting it would
      // hide the defect. Stop at the last good point and say why.
      monitor.NumericalFailure(it);
      break;
    }
    if (std::isfinite(f_new) && comparison >= 0) {
      success = true;
      ++n_success;
      w.swap(w_new);
      f_now = f_new;
      g_old.swap(g);
      g.swap(g_new);
      f_old = f_now;
    } else {
      success = false;
    }
    if (!std::isfinite(f_now)) {
      monitor.NumericalFailure(it);
      break;
    }
    // A rejected step leaves w where it was: it is not progress, nor a sign
    // of convergence (beta grows until a step succeeds or reaches kBetaMax).
    if (!monitor.Record(it, f_now, g.lpNorm<Eigen::Infinity>(), w, success)) break;
    if (!std::isfinite(comparison) || comparison < 0.25) beta = std::min(4.0 * beta, kBetaMax);
    if (comparison > 0.75) beta = std::max(0.5 * beta, kBetaMin);
    if (beta >= kBetaMax) {  // no step can decrease the loss any more
      monitor.Converged(Termination::kFunctionTolerance);
      break;
    }
    if (n_success == n) {
      d = -g;
      n_success = 0;
    } else if (success) {
      const double gamma = (g_old - g).dot(g) / mu;
      d = gamma * d - g;
    }
  }
  return monitor.Finish(w);
}

}  // namespace grasptune
