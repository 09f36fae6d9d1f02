// Hand-derived gradients against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nn/batching.h"
#include "nn/function.h"
#include "nn/optimizer.h"
#include "util/error.h"
#include "nn/mdn.h"
#include "nn/mlp.h"
#include "nn/random.h"
#include "test_problems.h"

namespace grasptune {
namespace {

using testing::NormalMatrix;

TEST(Gradient, MlpMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  Mlp mlp({3, 5, 4, 2});
  mlp.InitRandom(rng);
  MlpLoss loss(mlp, NormalMatrix(20, 3, rng), NormalMatrix(20, 2, rng));
  GradientCheckResult r = CheckGradient(loss, mlp.parameters());
  EXPECT_TRUE(r.ok) << "max rel error " << r.max_rel_error << " at " << r.worst_index;
  EXPECT_LT(r.max_rel_error, 1e-6);
}

TEST(Gradient, MdnMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  Mdn mdn(3, 4, 3, 2);
  Eigen::MatrixXd t = NormalMatrix(25, 2, rng);
  mdn.Init(t, rng);
  // Move away from the symmetric start so every term of the gradient matters.
  mdn.parameters() += NormalMatrix(mdn.num_parameters(), 1, rng, 0.3);
  MdnLoss loss(mdn, NormalMatrix(25, 3, rng), t);
  GradientCheckResult r = CheckGradient(loss, mdn.parameters());
  EXPECT_TRUE(r.ok) << "max rel error " << r.max_rel_error << " at " << r.worst_index;
  EXPECT_LT(r.max_rel_error, 1e-6);
}

TEST(Gradient, MdnHighDimensionalTargetsStayFinite) {
  // 16 outputs with narrow kernels: the naive likelihood product underflows.
  std::mt19937_64 rng(3);
  Mdn mdn(4, 3, 5, 16);
  Eigen::MatrixXd t = NormalMatrix(30, 16, rng, 5.0);
  mdn.Init(t, rng);
  MdnLoss loss(mdn, NormalMatrix(30, 4, rng), t);
  Eigen::VectorXd w = mdn.parameters();
  Eigen::VectorXd g;
  const double e = loss.EvaluateWithGradient(w, &g);
  EXPECT_TRUE(std::isfinite(e));
  EXPECT_TRUE(g.allFinite());
  EXPECT_TRUE(CheckGradient(loss, w, 1e-6, 1e-5).ok);
}

TEST(Gradient, BatchesSumToTheFullGradient) {
  std::mt19937_64 rng(5);
  Mdn mdn(2, 3, 2, 2);
  Eigen::MatrixXd t = NormalMatrix(10, 2, rng);
  mdn.Init(t, rng);
  MdnLoss loss(mdn, NormalMatrix(10, 2, rng), t);
  std::vector<int> order;
  ShuffleOrder(order, loss.num_samples(), 99);
  Eigen::VectorXd full, part, sum = Eigen::VectorXd::Zero(mdn.num_parameters());
  const double e = loss.EvaluateWithGradient(mdn.parameters(), &full);
  double e_sum = 0;
  ASSERT_EQ(loss.num_batches(4), 3);
  for (int b = 0; b < 3; ++b) {
    e_sum += loss.EvaluateBatchWithGradient(mdn.parameters(), order, b, 4, &part);
    sum += part;
  }
  EXPECT_NEAR(e, e_sum, 1e-10 * std::abs(e));
  EXPECT_LT((full - sum).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(Gradient, RunTimeCheckRejectsAWrongGradient) {
  class Wrong : public DifferentiableFunction {
   public:
    int num_parameters() const override { return 2; }
    double Evaluate(const Eigen::VectorXd& w) const override { return w.squaredNorm(); }
    double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
      *g = w;  // should be 2 w
      return w.squaredNorm();
    }
  } wrong;
  Eigen::VectorXd w(2);
  w << 1, -2;
  EXPECT_FALSE(CheckGradient(wrong, w).ok);
}

// f(w) = ||w||^2 with a gradient (or loss) that the test can spoil.
class Spoilt : public DifferentiableFunction {
 public:
  enum What { kNanGradientEntry, kNanLoss, kShortGradient };
  explicit Spoilt(What what) : what_(what) {}
  int num_parameters() const override { return 3; }
  double Evaluate(const Eigen::VectorXd& w) const override {
    return what_ == kNanLoss ? std::numeric_limits<double>::quiet_NaN() : w.squaredNorm();
  }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    *g = 2 * w;
    if (what_ == kNanGradientEntry) (*g)[1] = std::numeric_limits<double>::quiet_NaN();
    if (what_ == kShortGradient) g->conservativeResize(2);
    return Evaluate(w);
  }

 private:
  What what_;
};

TEST(Gradient, CheckRejectsANanGradientEntry) {
  Eigen::VectorXd w(3);
  w << 0.5, -1, 2;
  GradientCheckResult r = CheckGradient(Spoilt(Spoilt::kNanGradientEntry), w);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.worst_index, 1);
  EXPECT_FALSE(std::isfinite(r.max_rel_error));
}

TEST(Gradient, CheckRejectsANanLoss) {
  Eigen::VectorXd w(3);
  w << 0.5, -1, 2;
  EXPECT_FALSE(CheckGradient(Spoilt(Spoilt::kNanLoss), w).ok);
}

TEST(Gradient, CheckRejectsAGradientOfTheWrongSize) {
  Eigen::VectorXd w(3);
  w << 0.5, -1, 2;
  EXPECT_FALSE(CheckGradient(Spoilt(Spoilt::kShortGradient), w).ok);
}

TEST(Gradient, RunTimeCheckRejectsANanGradient) {
  OptimizerOptions o;
  o.max_iterations = 5;
  o.check_gradient = true;
  Spoilt f(Spoilt::kNanGradientEntry);
  Eigen::VectorXd w(3);
  w << 0.5, -1, 2;
  EXPECT_THROW(MakeOptimizer(OptimizerType::kRprop)->Optimize(f, w, nullptr, o), Error);
}

}  // namespace
}  // namespace grasptune
