#include <memory>

#include "nn/mlp.h"
#include "nn/mlp_core.h"
#include "nn/training.h"
#include "util/error.h"

namespace grasptune {

TrainingSummary TrainMlp(Mlp& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                         const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                         const TrainOptions& options) {
  const auto& s = model.layer_sizes();
  if (s.size() < 2) Fail("TrainMlp: the network has no layers");
  std::string why;
  if (!options.IsValid(&why)) Fail("TrainMlp: invalid training options: {}", why);
  CheckTrainingData("MLP training data", x, t, s.front(), s.back(), false);
  CheckTrainingData("MLP validation data", x_val, t_val, s.front(), s.back(), true);
  model.input_standardizer().Fit(x);
  model.target_standardizer().Fit(t);
  const Standardizer& in = model.input_standardizer();
  const Standardizer& out = model.target_standardizer();
  MlpLoss sse(model, in.Apply(x), out.Apply(t));
  PenalizedFunction penalized(sse, MlpWeightMask(s), options.weight_decay);
  const DifferentiableFunction& train = options.weight_decay > 0 ? static_cast<const DifferentiableFunction&>(penalized) : sse;
  std::unique_ptr<MlpLoss> validation;
  if (x_val.rows() > 0) validation = std::make_unique<MlpLoss>(model, in.Apply(x_val), out.Apply(t_val));
  return TrainWithRestarts(
      train, validation.get(), options,
      [&model](std::mt19937_64& rng, Eigen::VectorXd& w) {
        model.InitRandom(rng);
        w = model.parameters();
      },
      model.parameters());
}

}  // namespace grasptune
