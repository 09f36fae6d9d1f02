// `fallback`: the action-tuned selection, except on frames that no module
// recognises: where every module's reconstruction error lies above the
// largest it gave on its own validation frames, the pose comes from one
// ridge map on the pooled training frames (the estimate of `ridge`) instead
// of a module extrapolating to a view or pose it was not trained on.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/baseline.h"
#include "nn/linear_map.h"
#include "util/error.h"

namespace grasptune {
namespace {

class Fallback : public Baseline {
 public:
  std::string name() const override { return "fallback"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("fallback: needs the trained bank");
    if (d.x_val.rows() == 0 || d.val_module.size() != size_t(d.x_val.rows()))
      Fail("fallback: needs validation frames with their modules");
    bank_ = d.bank;
    map_ = FitRidge(d.x_train, d.t_train, d.x_val, d.t_val);
    const auto shared = SharedCandidates(d.candidates.get(), *bank_, d.x_val);
    const BankCandidates& c = *shared;
    limit_.assign(size_t(bank_->num_modules()), 0.0);
    for (long i = 0; i < c.errors.rows(); ++i) {
      const int m = d.val_module[size_t(i)];
      limit_[size_t(m)] = std::max(limit_[size_t(m)], c.errors(i, m));
    }
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    const auto shared = SharedCandidates(test.candidates.get(), *bank_, test.x);
    const BankCandidates& c = *shared;
    const Eigen::MatrixXd pooled = map_.Apply(test.x);
    BaselineOutput out;
    out.angles.resize(test.x.rows(), c.errors.cols() > 0 ? c.candidates.front().cols() : 0);
    out.selected.assign(size_t(test.x.rows()), 0);
    fallbacks_ = 0;
    for (long i = 0; i < test.x.rows(); ++i) {
      int best = 0;
      bool known = false;
      for (int j = 0; j < int(c.errors.cols()); ++j) {
        if (c.errors(i, j) < c.errors(i, best)) best = j;
        known = known || c.errors(i, j) <= limit_[size_t(j)];
      }
      out.selected[size_t(i)] = best;
      out.angles.row(i) = known ? c.candidates[size_t(best)].row(i) : pooled.row(i);
      fallbacks_ += !known;
    }
    frames_ = test.x.rows();
    return out;
  }
  std::string Describe() const override {
    return fmt::format("pooled ridge (lambda {:.4g}) on frames no module recognises: {} of {} test frames", map_.lambda,
                       fallbacks_, frames_);
  }

 private:
  const ModuleBank* bank_ = nullptr;
  LinearMap map_;
  std::vector<double> limit_;
  mutable long fallbacks_ = 0, frames_ = 0;
};

}  // namespace

std::unique_ptr<Baseline> MakeFallbackBaseline() { return std::make_unique<Fallback>(); }

}  // namespace grasptune
