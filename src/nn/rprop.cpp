// iRprop+ (Igel & Huesken 2000, "Improving the Rprop learning algorithm").
#include <algorithm>
#include <cmath>

#include "nn/optimizers.h"
#include "nn/training_monitor.h"

namespace grasptune {
namespace {
constexpr double kEtaPlus = 1.2, kEtaMinus = 0.5;
}

TrainingSummary RpropOptimizer::Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                                         const DifferentiableFunction* validation,
                                         const OptimizerOptions& options) const {
  TrainingMonitor monitor(name(), f, validation, options, w);
  const Eigen::Index n = w.size();
  Eigen::VectorXd g(n), g_prev = Eigen::VectorXd::Zero(n), dw = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd delta = Eigen::VectorXd::Constant(n, options.rprop_delta0), w_prev;
  double e = f.EvaluateWithGradient(w, &g);
  double e_prev = e;
  for (int it = 1; it <= options.max_iterations; ++it) {
    w_prev = w;
    // Backtrack only when the last step made the error worse ("+" variant).
    const bool error_rose = e > e_prev;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double s = g[i] * g_prev[i];
      if (s > 0) {
        delta[i] = std::min(delta[i] * kEtaPlus, options.rprop_delta_max);
        dw[i] = -(g[i] > 0 ? 1.0 : -1.0) * delta[i];
        w[i] += dw[i];
        g_prev[i] = g[i];
      } else if (s < 0) {
        delta[i] = std::max(delta[i] * kEtaMinus, options.rprop_delta_min);
        if (error_rose) w[i] -= dw[i];
        dw[i] = 0;
        g_prev[i] = 0;
      } else {
        dw[i] = g[i] > 0 ? -delta[i] : (g[i] < 0 ? delta[i] : 0.0);
        w[i] += dw[i];
        g_prev[i] = g[i];
      }
    }
    e_prev = e;
    e = f.EvaluateWithGradient(w, &g);
    if (!std::isfinite(e) || !g.allFinite()) {
      w = w_prev;
      monitor.NumericalFailure(it);
      break;
    }
    if (!monitor.Record(it, e, g.lpNorm<Eigen::Infinity>(), w)) break;
  }
  return monitor.Finish(w);
}

}  // namespace grasptune
