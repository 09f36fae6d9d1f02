#include <gtest/gtest.h>

#include "nn/optimizer.h"
#include "test_problems.h"
#include "util/error.h"

namespace grasptune {
namespace {

using testing::LeastSquares;
using testing::Rosenbrock;

OptimizerOptions Opts(int iterations) {
  OptimizerOptions o;
  o.max_iterations = iterations;
  o.patience = 0;
  o.function_tolerance = 0;
  return o;
}

TEST(Optimizer, RpropSolvesLeastSquares) {
  LeastSquares f(40, 6, 1);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  TrainingSummary s = MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, Opts(2000));
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-5) << s.BriefReport();
  EXPECT_LT(s.final_loss, s.initial_loss);
}

TEST(Optimizer, ScgSolvesLeastSquaresInFewSteps) {
  LeastSquares f(40, 6, 2);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  OptimizerOptions o = Opts(200);
  o.gradient_tolerance = 1e-12;
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, o);
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-8) << s.BriefReport();
  EXPECT_LT(s.iterations, 100);  // conjugate directions: about n successful steps
}

TEST(Optimizer, ScgFindsTheRosenbrockMinimum) {
  Rosenbrock f;
  Eigen::VectorXd w(2);
  w << -1.2, 1.0;
  TrainingSummary s = MakeOptimizer(OptimizerType::kScg)->Optimize(f, w, nullptr, Opts(5000));
  EXPECT_NEAR(w[0], 1.0, 1e-4) << s.BriefReport();
  EXPECT_NEAR(w[1], 1.0, 1e-4);
}

TEST(Optimizer, RpropFindsTheRosenbrockMinimum) {
  Rosenbrock f;
  Eigen::VectorXd w(2);
  w << -1.2, 1.0;
  OptimizerOptions o = Opts(20000);
  o.rprop_delta_min = 0;
  MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o);
  EXPECT_NEAR(w[0], 1.0, 1e-3);
  EXPECT_NEAR(w[1], 1.0, 2e-3);
}

TEST(Optimizer, AdamApproachesLeastSquares) {
  LeastSquares f(40, 6, 3);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  OptimizerOptions o = Opts(3000);
  o.learning_rate = 0.01;
  MakeOptimizer(OptimizerType::kAdam)->Optimize(f, w, nullptr, o);
  EXPECT_LT((w - f.Solution()).lpNorm<Eigen::Infinity>(), 1e-3);
}

TEST(Optimizer, EarlyStoppingKeepsTheBestValidationPoint) {
  // Train on one least-squares problem, validate on another: the validation
  // loss first falls then rises; the returned point must be its best one.
  LeastSquares train(30, 4, 4), val(30, 4, 5);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(4);
  OptimizerOptions o = Opts(500);
  o.patience = 20;
  TrainingSummary s = MakeOptimizer(OptimizerType::kRprop)->Optimize(train, w, &val, o);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : s.history)
    if (std::isfinite(r.validation_loss)) best = std::min(best, r.validation_loss);
  best = std::min(best, val.Evaluate(Eigen::VectorXd::Zero(4)));
  EXPECT_DOUBLE_EQ(s.best_validation_loss, best);
  EXPECT_DOUBLE_EQ(val.Evaluate(w), best);
  if (s.termination == Termination::kEarlyStopping) {
    EXPECT_EQ(s.iterations - s.best_iteration, o.patience);
  }
}

TEST(Optimizer, CallbackCanStop) {
  LeastSquares f(20, 3, 6);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3);
  OptimizerOptions o = Opts(100);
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
  OptimizerOptions o = Opts(5);
  o.check_gradient = true;
  EXPECT_NO_THROW(MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o));
}

}  // namespace
}  // namespace grasptune
