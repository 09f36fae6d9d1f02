// ridge: t = (x - mean_x) W + mean_t, W = (X'X + lambda I)^-1 X'T on the
// centred pooled training frames. lambda = c * trace(X'X) / D with c from
// {0, 1e-6, 1e-5, ..., 10}; the lowest validation error wins (the smallest
// lambda on ties).
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

#include "experiments/baseline.h"
#include "util/error.h"

namespace grasptune {
namespace {

class Ridge : public Baseline {
 public:
  std::string name() const override { return "ridge"; }
  void Fit(const BaselineFitData& d) override {
    if (d.x_train.rows() == 0 || d.x_train.rows() != d.t_train.rows()) Fail("ridge: no training frames");
    mx_ = d.x_train.colwise().mean();
    mt_ = d.t_train.colwise().mean();
    const Eigen::MatrixXd xc = d.x_train.rowwise() - mx_;
    const Eigen::MatrixXd tc = d.t_train.rowwise() - mt_;
    const Eigen::MatrixXd xtx = xc.transpose() * xc, xtt = xc.transpose() * tc;
    const double scale = std::max(xtx.trace() / double(xtx.rows()), 1e-300);
    const std::vector<double> grid{0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1, 1, 3, 10};
    best_ = INFINITY;
    for (double c : grid) {
      Eigen::MatrixXd a = xtx;
      a.diagonal().array() += c * scale;
      // LDLT copes with the singular X'X of c = 0 when D > N (a pseudo-solution).
      Eigen::MatrixXd w = a.ldlt().solve(xtt);
      if (!w.allFinite()) continue;
      const double err = d.x_val.rows() ? MeanSquaredError(Apply(w, d.x_val), d.t_val) : 0;
      if (err < best_ || w_.size() == 0) {
        best_ = err;
        w_ = std::move(w);
        lambda_ = c * scale;
        factor_ = c;
      }
    }
    if (w_.size() == 0) Fail("ridge: every lambda gave a non-finite solution");
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = Apply(w_, test.x);
    return out;
  }
  std::string Describe() const override {
    return fmt::format("lambda {:.4g} ({:g} x trace/D; validation MSE {:.4g} deg^2)", lambda_, factor_, best_);
  }

 private:
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& w, const Eigen::MatrixXd& x) const {
    return ((x.rowwise() - mx_) * w).rowwise() + mt_;
  }
  Eigen::RowVectorXd mx_, mt_;
  Eigen::MatrixXd w_;
  double lambda_ = 0, factor_ = 0, best_ = INFINITY;
};

}  // namespace

std::unique_ptr<Baseline> MakeRidgeBaseline() { return std::make_unique<Ridge>(); }

}  // namespace grasptune
