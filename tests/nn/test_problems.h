#pragma once
// Small problems with known answers, shared by the nn tests.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "nn/function.h"
#include "nn/random.h"
#include "util/linalg.h"

namespace grasptune::testing {

// rows x cols of independent N(0, scale^2) draws, in storage order.
inline Eigen::MatrixXd NormalMatrix(int rows, int cols, std::mt19937_64& rng, double scale = 1.0) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * Normal(rng);
  return m;
}

// 0.5 ||A w - b||^2 with a known minimiser w* = (A^T A)^-1 A^T b.
class LeastSquares : public DifferentiableFunction {
 public:
  LeastSquares(int rows, int cols, unsigned long long seed) : a_(rows, cols), b_(rows) {
    std::mt19937_64 rng(seed);
    for (int i = 0; i < a_.size(); ++i) a_.data()[i] = Normal(rng);
    for (int i = 0; i < rows; ++i) b_[i] = Normal(rng);
  }
  Eigen::VectorXd Solution() const { return LeastSquaresSolution(a_, b_); }
  int num_parameters() const override { return int(a_.cols()); }
  double Evaluate(const Eigen::VectorXd& w) const override { return 0.5 * (a_ * w - b_).squaredNorm(); }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    Eigen::VectorXd r = a_ * w - b_;
    *g = a_.transpose() * r;
    return 0.5 * r.squaredNorm();
  }

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
};

// Rosenbrock's valley, minimum 0 at (1, 1).
class Rosenbrock : public DifferentiableFunction {
 public:
  int num_parameters() const override { return 2; }
  double Evaluate(const Eigen::VectorXd& w) const override {
    return 100 * std::pow(w[1] - w[0] * w[0], 2) + std::pow(1 - w[0], 2);
  }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    g->resize(2);
    (*g)[0] = -400 * w[0] * (w[1] - w[0] * w[0]) - 2 * (1 - w[0]);
    (*g)[1] = 200 * (w[1] - w[0] * w[0]);
    return Evaluate(w);
  }
};

// Bishop's inverse problem: t ~ U(0,1), x = t + 0.3 sin(2 pi t) + U(-0.1, 0.1).
// Returns x (N x 1) and t (N x 1); the task is to learn t from x.
inline void BishopData(int n, unsigned long long seed, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
  std::mt19937_64 rng(seed);
  x->resize(n, 1);
  t->resize(n, 1);
  for (int i = 0; i < n; ++i) {
    const double ti = Uniform01(rng);
    (*t)(i, 0) = ti;
    (*x)(i, 0) = ti + 0.3 * std::sin(2 * M_PI * ti) + Uniform(rng, -0.1, 0.1);
  }
}

// All t in [0, 1] with t + 0.3 sin(2 pi t) = x, by bisection on sign changes.
inline std::vector<double> BishopBranches(double x) {
  auto f = [x](double t) { return t + 0.3 * std::sin(2 * M_PI * t) - x; };
  std::vector<double> roots;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) {
    double lo = double(i) / steps, hi = double(i + 1) / steps;
    if (f(lo) == 0) roots.push_back(lo);
    if (f(lo) * f(hi) >= 0) continue;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

}  // namespace grasptune::testing
