#pragma once
// The concrete optimizers behind MakeOptimizer. Use them directly only when a
// caller needs a specific one; OptimizerType is the usual way to choose.
#include "nn/optimizer.h"

namespace grasptune {

// iRprop+ (Igel & Huesken 2000): per-weight adaptive steps from gradient
// signs, with weight backtracking when the error rises. Full batch.
class RpropOptimizer : public Optimizer {
 public:
  std::string name() const override { return "rprop"; }
  TrainingSummary Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                           const DifferentiableFunction* validation,
                           const OptimizerOptions& options) const override;
};

// Scaled conjugate gradients (Moller 1993): conjugate directions with a
// Levenberg-Marquardt style scale instead of a line search. Full batch.
class ScgOptimizer : public Optimizer {
 public:
  std::string name() const override { return "scg"; }
  TrainingSummary Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                           const DifferentiableFunction* validation,
                           const OptimizerOptions& options) const override;
};

// Adam (Kingma & Ba 2015) over mini-batches; one iteration is one epoch.
class AdamOptimizer : public Optimizer {
 public:
  std::string name() const override { return "adam"; }
  TrainingSummary Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                           const DifferentiableFunction* validation,
                           const OptimizerOptions& options) const override;
};

}  // namespace grasptune
