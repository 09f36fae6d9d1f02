#pragma once
// Bookkeeping every optimizer shares: option checks, the optional gradient
// check, per-iteration records, validation and early stopping, tolerances and
// the user callback. Optimizers only compute steps and report each iteration.
#include <Eigen/Core>
#include <deque>

#include "nn/optimizer.h"
#include "util/progress.h"

namespace grasptune {

class TrainingMonitor {
 public:
  // Throws Error on invalid options or a failed gradient check at w0.
  TrainingMonitor(std::string optimizer, const DifferentiableFunction& f,
                  const DifferentiableFunction* validation, const OptimizerOptions& options,
                  const Eigen::VectorXd& w0);
  double initial_loss() const { return summary_.initial_loss; }
  // Reports that iteration `iteration` ended at w with training loss `loss`;
  // grad_max_norm is the max-norm of the gradient there (NaN if unknown).
  // Returns false when training must stop (termination() says why).
  // moved = false reports a rejected step (w unchanged since the last
  // record): it counts toward max_iterations and reaches the callback, but is
  // neither validated nor counted toward patience or the tolerance tests.
  bool Record(int iteration, double loss, double grad_max_norm, const Eigen::VectorXd& w,
              bool moved = true);
  // Stops with kNumericalFailure (a non-finite loss) after `iteration`.
  void NumericalFailure(int iteration);
  // Records convergence detected by the optimizer itself (e.g. zero gradient).
  void Converged(Termination why) { summary_.termination = why; }
  Termination termination() const { return summary_.termination; }
  // Final summary; with a validation function w becomes the best point seen.
  // The final loss is evaluated at the returned w.
  TrainingSummary Finish(Eigen::VectorXd& w);

 private:
  const DifferentiableFunction& f_;
  const DifferentiableFunction* validation_;
  const OptimizerOptions& options_;
  TrainingSummary summary_;
  Stopwatch clock_;
  Eigen::VectorXd best_w_;
  int since_best_ = 0;
  std::deque<double> recent_losses_;  // last 11 losses, for the tolerance test
};

}  // namespace grasptune
