// mean-pose: the mean training pose for every input (RMS about 1 by design).
#include <fmt/format.h>

#include "experiments/baseline.h"
#include "util/error.h"

namespace grasptune {
namespace {

class MeanPose : public Baseline {
 public:
  std::string name() const override { return "mean-pose"; }
  void Fit(const BaselineFitData& d) override {
    if (d.t_train.rows() == 0) Fail("mean-pose: no training frames");
    mean_ = d.t_train.colwise().mean();
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = mean_.replicate(test.x.rows(), 1);
    return out;
  }
  std::string Describe() const override { return "mean of the training poses"; }

 private:
  Eigen::RowVectorXd mean_;
};

}  // namespace

std::unique_ptr<Baseline> MakeMeanPoseBaseline() { return std::make_unique<MeanPose>(); }

}  // namespace grasptune
