#include <memory>

#include "nn/mdn.h"
#include "nn/mlp_core.h"
#include "nn/training.h"
#include "util/error.h"

namespace grasptune {

TrainingSummary TrainMdn(Mdn& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                         const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                         const TrainOptions& options) {
  if (model.kernels() < 1) Fail("TrainMdn: the network has no kernels (construct it with its sizes)");
  std::string why;
  if (!options.IsValid(&why)) Fail("TrainMdn: invalid training options: {}", why);
  CheckTrainingData("MDN training data", x, t, model.inputs(), model.outputs(), false);
  CheckTrainingData("MDN validation data", x_val, t_val, model.inputs(), model.outputs(), true);
  model.set_sigma_floor(options.sigma_floor);
  if (options.shared_input_scale)
    model.input_standardizer().FitSharedScale(x);
  else
    model.input_standardizer().Fit(x);
  model.target_standardizer().Fit(t);
  const Eigen::MatrixXd xs = model.input_standardizer().Apply(x);
  const Eigen::MatrixXd ts = model.target_standardizer().Apply(t);
  MdnLoss nll(model, xs, ts);
  PenalizedFunction penalized(nll, MlpWeightMask({model.inputs(), model.hidden(), model.kernels() * (2 + model.outputs())}),
                              options.weight_decay);
  const DifferentiableFunction& train = options.weight_decay > 0 ? static_cast<const DifferentiableFunction&>(penalized) : nll;
  std::unique_ptr<DifferentiableFunction> validation;
  if (x_val.rows() > 0) {
    Eigen::MatrixXd xv = model.input_standardizer().Apply(x_val), tv = model.target_standardizer().Apply(t_val);
    if (options.validate_estimate)
      validation = std::make_unique<MdnEstimateError>(model, std::move(xv), std::move(tv));
    else
      validation = std::make_unique<MdnLoss>(model, std::move(xv), std::move(tv));
  }
  return TrainWithRestarts(
      train, validation.get(), options,
      [&model, &ts](std::mt19937_64& rng, Eigen::VectorXd& w) {
        model.Init(ts, rng);
        w = model.parameters();
      },
      model.parameters());
}

}  // namespace grasptune
