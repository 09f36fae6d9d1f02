// ridge: one linear map on the pooled training frames (nn/linear_map.h),
// lambda chosen on the pooled validation frames.
#include <fmt/format.h>

#include "experiments/baseline.h"
#include "nn/linear_map.h"
#include "util/error.h"

namespace grasptune {
namespace {

class Ridge : public Baseline {
 public:
  std::string name() const override { return "ridge"; }
  void Fit(const BaselineFitData& d) override { map_ = FitRidge(d.x_train, d.t_train, d.x_val, d.t_val); }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = map_.Apply(test.x);
    return out;
  }
  std::string Describe() const override {
    return fmt::format("lambda {:.4g} ({:g} x trace/D; validation MSE {:.4g} deg^2)", map_.lambda, map_.factor,
                       map_.validation_mse);
  }

 private:
  LinearMap map_;
};

}  // namespace

std::unique_ptr<Baseline> MakeRidgeBaseline() { return std::make_unique<Ridge>(); }

}  // namespace grasptune
