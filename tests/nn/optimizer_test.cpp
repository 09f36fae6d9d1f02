#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nn/optimizer.h"
#include "test_problems.h"
#include "util/error.h"

namespace grasptune {
namespace {

using testing::LeastSquares;
using testing::Rosenbrock;

OptimizerOptions NoStopOpts(int iterations) {
  OptimizerOptions o;
  o.max_iterations = iterations;
  o.patience = 0;
  o.function_tolerance = 0;
  return o;
}

TEST(Optimizer, RpropSolvesLeastSquares) {
  LeastSquares f(40, 6, 1);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  TrainingSummary s = MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, NoStopOpts(2000));
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-5) << s.BriefReport();
  EXPECT_LT(s.final_loss, s.initial_loss);
}

TEST(Optimizer, ScgSolvesLeastSquaresInFewSteps) {
  LeastSquares f(40, 6, 2);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  OptimizerOptions o = NoStopOpts(200);
  o.gradient_tolerance = 1e-12;
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, o);
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-8) << s.BriefReport();
  EXPECT_LT(s.iterations, 100);  // conjugate directions: about n successful steps
}

TEST(Optimizer, ScgFindsTheRosenbrockMinimum) {
  Rosenbrock f;
  Eigen::VectorXd w(2);
  w << -1.2, 1.0;
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, NoStopOpts(5000));
  EXPECT_NEAR(w[0], 1.0, 1e-4) << s.BriefReport();
  EXPECT_NEAR(w[1], 1.0, 1e-4);
}

TEST(Optimizer, RpropFindsTheRosenbrockMinimum) {
  Rosenbrock f;
  Eigen::VectorXd w(2);
  w << -1.2, 1.0;
  OptimizerOptions o = NoStopOpts(20000);
  o.rprop_delta_min = 0;
  MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o);
  EXPECT_NEAR(w[0], 1.0, 1e-3);
  EXPECT_NEAR(w[1], 1.0, 2e-3);
}

TEST(Optimizer, AdamApproachesLeastSquares) {
  LeastSquares f(40, 6, 3);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  OptimizerOptions o = NoStopOpts(3000);
  o.learning_rate = 0.01;
  MakeOptimizer(OptimizerType::kAdam)->Optimize(f, w, nullptr, o);
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-3);
}

// 0.5 ||w - c||^2: a training or validation loss with a chosen minimum.
class Bowl : public DifferentiableFunction {
 public:
  explicit Bowl(Eigen::VectorXd centre) : c_(std::move(centre)) {}
  int num_parameters() const override { return int(c_.size()); }
  double Evaluate(const Eigen::VectorXd& w) const override { return 0.5 * (w - c_).squaredNorm(); }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    *g = w - c_;
    return Evaluate(w);
  }

 private:
  Eigen::VectorXd c_;
};

TEST(Optimizer, EarlyStoppingKeepsTheBestValidationPoint) {
  // Built to trigger early stopping: training pulls w from 0 to (2, 2, 2, 2),
  // validation is best at (1, 1, 1, 1), half way, so its loss first falls
  // then rises for good, long before the iteration cap.
  Bowl train(Eigen::VectorXd::Constant(4, 2.0)), val(Eigen::VectorXd::Constant(4, 1.0));
  Eigen::VectorXd w = Eigen::VectorXd::Zero(4);
  OptimizerOptions o = NoStopOpts(500);
  o.patience = 20;
  TrainingSummary s = MakeOptimizer(OptimizerType::kRprop)->Optimize(train, w, &val, o);
  ASSERT_EQ(s.termination, Termination::kEarlyStopping) << s.BriefReport();
  EXPECT_EQ(s.iterations - s.best_iteration, o.patience);
  EXPECT_LT(s.iterations, 500);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : s.history)
    if (std::isfinite(r.validation_loss)) best = std::min(best, r.validation_loss);
  best = std::min(best, val.Evaluate(Eigen::VectorXd::Zero(4)));
  EXPECT_DOUBLE_EQ(s.best_validation_loss, best);
  EXPECT_DOUBLE_EQ(val.Evaluate(w), best);  // the returned point is the best one
  EXPECT_LT(val.Evaluate(w), val.Evaluate(Eigen::VectorXd::Zero(4)));
  EXPECT_GT(train.Evaluate(w), 0.1);  // stopped well before the training minimum
}

TEST(Optimizer, CallbackCanStop) {
  LeastSquares f(20, 3, 6);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3);
  OptimizerOptions o = NoStopOpts(100);
  int calls = 0;
  o.callback = [&calls](const IterationRecord& r) { return ++calls < 5 && r.iteration < 100; };
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, o);
  EXPECT_EQ(s.termination, Termination::kUserRequested);
  EXPECT_EQ(s.iterations, 5);
  EXPECT_EQ(int(s.history.size()), 5);
}

TEST(Optimizer, InvalidOptionsAreErrors) {
  LeastSquares f(20, 3, 7);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3);
  OptimizerOptions o;
  o.validation_every = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("validation_every"), std::string::npos);
  EXPECT_THROW(MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o), Error);
  Eigen::VectorXd wrong_size(5);
  EXPECT_THROW(MakeOptimizer(OptimizerType::kScg)->Optimize(f, wrong_size, nullptr, OptimizerOptions()), Error);
}

TEST(Optimizer, NamesRoundTrip) {
  for (OptimizerType t : {OptimizerType::kRprop, OptimizerType::kScg, OptimizerType::kAdam})
    EXPECT_EQ(StringToOptimizerType(OptimizerTypeToString(t)), t);
  EXPECT_THROW(StringToOptimizerType("lbfgs"), Error);
  EXPECT_STREQ(TerminationToString(Termination::kEarlyStopping), "early_stopping");
}

TEST(Optimizer, RunTimeGradientCheckPassesForACorrectGradient) {
  LeastSquares f(20, 3, 8);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(3);
  OptimizerOptions o = NoStopOpts(5);
  o.check_gradient = true;
  EXPECT_NO_THROW(MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o));
}

}  // namespace
}  // namespace grasptune
