#include "nn/function.h"

#include <algorithm>
#include <cmath>

namespace grasptune {

GradientCheckResult CheckGradient(const DifferentiableFunction& f, const Eigen::VectorXd& w,
                                  double step, double rel_tolerance) {
  Eigen::VectorXd g;
  f.EvaluateWithGradient(w, &g);
  GradientCheckResult r;
  Eigen::VectorXd probe = w;
  for (int i = 0; i < w.size(); ++i) {
    // A step relative to the weight keeps the difference above rounding noise
    // for large weights and below curvature effects for small ones.
    const double h = step * std::max(1.0, std::abs(w[i]));
    probe[i] = w[i] + h;
    const double fp = f.Evaluate(probe);
    probe[i] = w[i] - h;
    const double fm = f.Evaluate(probe);
    probe[i] = w[i];
    const double numeric = (fp - fm) / (2 * h);
    const double abs_err = std::abs(numeric - g[i]);
    const double rel_err = abs_err / std::max({1.0, std::abs(numeric), std::abs(g[i])});
    r.max_abs_error = std::max(r.max_abs_error, abs_err);
    if (rel_err > r.max_rel_error || r.worst_index < 0) {
      r.max_rel_error = std::max(r.max_rel_error, rel_err);
      r.worst_index = i;
    }
  }
  r.ok = std::isfinite(r.max_rel_error) && r.max_rel_error <= rel_tolerance;
  return r;
}

}  // namespace grasptune
