#include "nn/function.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grasptune {

GradientCheckResult CheckGradient(const DifferentiableFunction& f, const Eigen::VectorXd& w,
                                  double step, double rel_tolerance) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  GradientCheckResult r;
  Eigen::VectorXd g;
  const double loss = f.EvaluateWithGradient(w, &g);
  // A non-finite loss, or a gradient of the wrong size, fails outright: no
  // comparison can vouch for it.
  if (!std::isfinite(loss) || g.size() != w.size()) {
    r.max_abs_error = r.max_rel_error = kInf;
    return r;
  }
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
    double abs_err = std::abs(numeric - g[i]);
    double rel_err = abs_err / std::max({1.0, std::abs(numeric), std::abs(g[i])});
    // NaN compares false with everything, so it would slip past every max and
    // every tolerance below: count a non-finite entry as an infinite error.
    if (!std::isfinite(rel_err)) abs_err = rel_err = kInf;
    r.max_abs_error = std::max(r.max_abs_error, abs_err);
    if (rel_err > r.max_rel_error || r.worst_index < 0) {
      r.max_rel_error = rel_err;
      r.worst_index = i;
    }
  }
  r.ok = r.max_rel_error <= rel_tolerance;
  return r;
}

}  // namespace grasptune
