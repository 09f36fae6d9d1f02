#pragma once
// What every optimizer minimises: a loss and its gradient over one flat
// parameter vector (the ensmallen pattern). Networks provide these over a data
// set; optimizers never know which network they train.
#include <Eigen/Core>
#include <vector>

namespace grasptune {

class DifferentiableFunction {
 public:
  virtual ~DifferentiableFunction() = default;
  virtual int num_parameters() const = 0;
  virtual double Evaluate(const Eigen::VectorXd& w) const = 0;
  // Returns the loss and writes the gradient (resized to num_parameters()).
  virtual double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* gradient) const = 0;
  // Mini-batch access for stochastic optimizers (Adam). The optimizer owns the
  // order of the samples (a permutation of 0..num_samples()-1, or empty: their
  // own order) and passes it in, so a function has no state that a const call
  // changes and may be evaluated from several threads. Default: one batch.
  virtual int num_samples() const { return 0; }
  virtual int num_batches(int /*batch_size*/) const { return 1; }
  virtual double EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& /*order*/,
                                           int /*batch*/, int /*batch_size*/, Eigen::VectorXd* gradient) const {
    return EvaluateWithGradient(w, gradient);
  }
};

struct GradientCheckResult {
  double max_abs_error = 0, max_rel_error = 0;
  int worst_index = -1;
  bool ok = false;
};
// Central finite differences against EvaluateWithGradient at w. A non-finite
// loss at w, a gradient of the wrong size, or a non-finite entry (analytic or
// numeric) counts as an infinite error, so `ok` is false.
GradientCheckResult CheckGradient(const DifferentiableFunction& f, const Eigen::VectorXd& w,
                                  double step = 1e-6, double rel_tolerance = 1e-5);

}  // namespace grasptune
