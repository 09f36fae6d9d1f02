#pragma once
// One optimizer interface (iRprop+, scaled conjugate gradients, Adam), with
// early stopping on a validation function, limits, and callbacks.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nn/function.h"

namespace grasptune {

enum class OptimizerType { kRprop, kScg, kAdam };
const char* OptimizerTypeToString(OptimizerType t);  // "rprop", "scg", "adam"
OptimizerType StringToOptimizerType(const std::string& s);  // throws Error

enum class Termination { kMaxIterations, kGradientTolerance, kFunctionTolerance, kEarlyStopping,
                         kUserRequested, kNumericalFailure };
const char* TerminationToString(Termination t);

struct IterationRecord {
  int iteration = 0;
  double loss = 0;
  double validation_loss = 0;  // NaN when there is no validation function
  double seconds = 0;
};

struct OptimizerOptions {
  int max_iterations = 1000;
  double gradient_tolerance = 1e-10;  // on the max-norm of the gradient
  double function_tolerance = 1e-12;  // relative change over 10 iterations
  // Early stopping: stop when the validation loss has not improved for this
  // many iterations (0 disables) and return the best parameters seen.
  int patience = 100;
  int validation_every = 1;
  // Adam only.
  int batch_size = 64;
  double learning_rate = 1e-3;
  // Rprop only (Igel & Huesken constants).
  double rprop_delta0 = 0.05, rprop_delta_min = 1e-6, rprop_delta_max = 50;
  unsigned long long seed = 1;  // for stochastic optimizers
  bool check_gradient = false;  // run a finite-difference check before starting
  // Called after every iteration; return false to stop.
  std::function<bool(const IterationRecord&)> callback;
  bool IsValid(std::string* error) const;
};

struct TrainingSummary {
  std::string optimizer;
  Termination termination = Termination::kMaxIterations;
  int iterations = 0;
  double initial_loss = 0, final_loss = 0;
  double best_validation_loss = 0;  // NaN without validation
  int best_iteration = 0;
  double seconds = 0;
  unsigned long long seed = 0;
  int restarts = 1, best_restart = 0;  // TrainMlp/TrainMdn: which restart was kept
  std::vector<IterationRecord> history;
  std::string BriefReport() const;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  // Minimises f from w (updated in place; with a validation function, w ends
  // at the best validation point).
  virtual TrainingSummary Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                                   const DifferentiableFunction* validation,
                                   const OptimizerOptions& options) const = 0;
};

std::unique_ptr<Optimizer> MakeOptimizer(OptimizerType type);

}  // namespace grasptune
