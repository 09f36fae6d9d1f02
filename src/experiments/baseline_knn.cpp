// knn: the mean pose of the k nearest training frames (Euclidean distance in
// feature space; ties broken by training order). k from {1, 2, 3, 5, 8, 13,
// 21, 34, 55} (at most the number of training frames); the lowest validation
// error wins (the smallest k on ties).
#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "experiments/baseline.h"
#include "util/error.h"

namespace grasptune {
namespace {

// Per query row, the indices of its `k` nearest training rows, nearest first.
std::vector<std::vector<int>> Nearest(const Eigen::MatrixXd& train, const Eigen::MatrixXd& query, int k) {
  const Eigen::VectorXd tn = train.rowwise().squaredNorm();
  std::vector<std::vector<int>> out(query.rows());
  constexpr long kChunk = 256;
  std::vector<int> order(train.rows());
  for (long r0 = 0; r0 < query.rows(); r0 += kChunk) {
    const long n = std::min(kChunk, long(query.rows()) - r0);
    const Eigen::MatrixXd q = query.middleRows(r0, n);
    const Eigen::MatrixXd d2 = (-2.0 * q * train.transpose()).rowwise() + tn.transpose();  // + |q|^2: same order
    for (long i = 0; i < n; ++i) {
      std::iota(order.begin(), order.end(), 0);
      auto less = [&](int a, int b) { return d2(i, a) < d2(i, b) || (d2(i, a) == d2(i, b) && a < b); };
      std::partial_sort(order.begin(), order.begin() + k, order.end(), less);
      out[r0 + i].assign(order.begin(), order.begin() + k);
    }
  }
  return out;
}

Eigen::MatrixXd MeanOfNearest(const std::vector<std::vector<int>>& nn, const Eigen::MatrixXd& t, int k) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(long(nn.size()), t.cols());
  for (size_t i = 0; i < nn.size(); ++i) {
    for (int j = 0; j < k; ++j) out.row(i) += t.row(nn[i][j]);
    out.row(i) /= double(k);
  }
  return out;
}

class Knn : public Baseline {
 public:
  std::string name() const override { return "knn"; }
  void Fit(const BaselineFitData& d) override {
    if (d.x_train.rows() == 0 || d.x_train.rows() != d.t_train.rows()) Fail("knn: no training frames");
    x_ = d.x_train;
    t_ = d.t_train;
    std::vector<int> grid;
    for (int k : {1, 2, 3, 5, 8, 13, 21, 34, 55})
      if (k <= x_.rows()) grid.push_back(k);
    k_ = grid.front();
    best_ = INFINITY;
    if (d.x_val.rows() == 0) return;
    const auto nn = Nearest(x_, d.x_val, grid.back());
    for (int k : grid) {
      const double err = MeanSquaredError(MeanOfNearest(nn, t_, k), d.t_val);
      if (err < best_) {
        best_ = err;
        k_ = k;
      }
    }
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = MeanOfNearest(Nearest(x_, test.x, k_), t_, k_);
    return out;
  }
  std::string Describe() const override { return fmt::format("k {} (validation MSE {:.4g} deg^2)", k_, best_); }
  int k() const { return k_; }

 private:
  Eigen::MatrixXd x_, t_;
  int k_ = 1;
  double best_ = INFINITY;
};

}  // namespace

std::unique_ptr<Baseline> MakeKnnBaseline() { return std::make_unique<Knn>(); }

}  // namespace grasptune
