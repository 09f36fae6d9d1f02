#include <memory>

#include "nn/mdn.h"
#include "nn/training.h"
#include "util/error.h"

namespace grasptune {

TrainingSummary TrainMdn(Mdn& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                         const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                         const TrainOptions& options) {
  if (model.kernels() < 1) Fail("TrainMdn: the network has no kernels (construct it with its sizes)");
  CheckTrainingData("MDN training data", x, t, model.inputs(), model.outputs(), false);
  CheckTrainingData("MDN validation data", x_val, t_val, model.inputs(), model.outputs(), true);
  model.input_standardizer().Fit(x);
  model.target_standardizer().Fit(t);
  const Eigen::MatrixXd xs = model.input_standardizer().Apply(x);
  const Eigen::MatrixXd ts = model.target_standardizer().Apply(t);
  MdnLoss train(model, xs, ts);
  std::unique_ptr<MdnLoss> validation;
  if (x_val.rows() > 0)
    validation = std::make_unique<MdnLoss>(model, model.input_standardizer().Apply(x_val),
                                           model.target_standardizer().Apply(t_val));
  return TrainWithRestarts(
      train, validation.get(), options,
      [&model, &ts](std::mt19937_64& rng, Eigen::VectorXd& w) {
        model.Init(ts, rng);
        w = model.parameters();
      },
      model.parameters());
}

}  // namespace grasptune
