// What optimizers and the restart loop do when the function misbehaves:
// non-finite losses and gradients, runs of rejected steps, diverged restarts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nn/mlp.h"
#include "nn/optimizer.h"
#include "nn/training.h"
#include "test_problems.h"

namespace grasptune {
namespace {

using testing::LeastSquares;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Wraps f; EvaluateWithGradient calls number [first, last] (counted from 1)
// return a NaN loss, or, with nan_gradient, the true loss and a NaN gradient.
class Faulty : public DifferentiableFunction {
 public:
  Faulty(const DifferentiableFunction& f, int first, int last, bool nan_gradient)
      : f_(f), first_(first), last_(last), nan_gradient_(nan_gradient) {}
  int num_parameters() const override { return f_.num_parameters(); }
  double Evaluate(const Eigen::VectorXd& w) const override { return f_.Evaluate(w); }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    const double e = f_.EvaluateWithGradient(w, g);
    ++calls_;
    if (calls_ < first_ || calls_ > last_) return e;
    if (!nan_gradient_) return kNaN;
    (*g)[0] = kNaN;
    return e;
  }
  int calls() const { return calls_; }

 private:
  const DifferentiableFunction& f_;
  int first_, last_;
  bool nan_gradient_;
  mutable int calls_ = 0;
};

OptimizerOptions Opts(int iterations) {
  OptimizerOptions o;
  o.max_iterations = iterations;
  o.patience = 0;
  return o;
}

TEST(OptimizerFailure, ScgRejectedStepsAreNotConvergence) {
  // Calls 3..14 fail (a NaN loss: SCG rejects the step and raises beta), 12
  // rejections in a row at an unchanged loss. They must not read as the
  // loss having stopped changing: SCG recovers and reaches the minimum.
  LeastSquares ls(40, 6, 3);
  Faulty f(ls, 3, 14, false);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, Opts(500));
  EXPECT_GT(f.calls(), 14);
  EXPECT_NE(s.termination, Termination::kMaxIterations) << s.BriefReport();
  EXPECT_LT((w - ls.Solution()).lpNorm<Eigen::Infinity>(), 1e-5) << s.BriefReport();
}

TEST(OptimizerFailure, ScgRejectedStepsDoNotExhaustPatience) {
  // With a validation function and patience 10, the same 12 rejections (no
  // step, so no new validation point) must not end training early.
  LeastSquares ls(40, 6, 4);
  Faulty f(ls, 3, 14, false);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  OptimizerOptions o = Opts(500);
  o.patience = 10;
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, &ls, o);
  EXPECT_NE(s.termination, Termination::kEarlyStopping) << s.BriefReport();
  EXPECT_LT((w - ls.Solution()).lpNorm<Eigen::Infinity>(), 1e-5) << s.BriefReport();
}

TEST(OptimizerFailure, ScgStopsOnANonFiniteGradient) {
  // From the 4th call on, the loss is finite but the gradient is NaN.
  LeastSquares ls(40, 6, 5);
  Faulty f(ls, 4, 1 << 30, true);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, Opts(200));
  EXPECT_EQ(s.termination, Termination::kNumericalFailure) << s.BriefReport();
  EXPECT_TRUE(w.allFinite());
  EXPECT_LE(s.final_loss, s.initial_loss);
}

TEST(OptimizerFailure, EveryOptimizerReportsANonFiniteStart) {
  LeastSquares ls(10, 3, 6);
  for (OptimizerType type : {OptimizerType::kScg, OptimizerType::kRprop}) {
    Faulty f(ls, 1, 1 << 30, true);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(3);
    TrainingSummary s = MakeOptimizer(type)->Optimize(f, w, nullptr, Opts(50));
    EXPECT_EQ(s.termination, Termination::kNumericalFailure) << OptimizerTypeToString(type);
    EXPECT_TRUE(w.allFinite()) << OptimizerTypeToString(type);
  }
}

// A validation function that is NaN while `diverged` is set.
class SwitchableValidation : public DifferentiableFunction {
 public:
  SwitchableValidation(const DifferentiableFunction& f, const bool& diverged) : f_(f), diverged_(diverged) {}
  int num_parameters() const override { return f_.num_parameters(); }
  double Evaluate(const Eigen::VectorXd& w) const override { return diverged_ ? kNaN : f_.Evaluate(w); }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    return diverged_ ? kNaN : f_.EvaluateWithGradient(w, g);
  }

 private:
  const DifferentiableFunction& f_;
  const bool& diverged_;
};

TEST(OptimizerFailure, ADivergedFirstRestartIsReplaced) {
  LeastSquares ls(30, 4, 7);
  bool diverged = false;
  SwitchableValidation validation(ls, diverged);
  TrainOptions o;
  o.optimizer = OptimizerType::kScg;
  o.optimizer_options = Opts(100);
  o.restarts = 3;
  int restart = 0;
  Eigen::VectorXd w;
  TrainingSummary s = TrainWithRestarts(ls, &validation, o,
                                        [&](std::mt19937_64&, Eigen::VectorXd& v) {
                                          diverged = restart++ == 0;  // only restart 0 diverges
                                          v = Eigen::VectorXd::Zero(4);
                                        },
                                        w);
  EXPECT_EQ(s.best_restart, 1);
  EXPECT_TRUE(std::isfinite(s.best_validation_loss));
}

}  // namespace
}  // namespace grasptune
