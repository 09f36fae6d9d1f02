#include "nn/mdn.h"
#include "nn/mdn_core.h"
#include "nn/mlp_core.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {

MdnEstimateError::MdnEstimateError(const Mdn& model, Eigen::MatrixXd x, Eigen::MatrixXd t)
    : sizes_(MdnSizes::Of(model)), num_parameters_(model.num_parameters()) {
  if (x.rows() != t.rows()) Fail("MDN estimate error: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.rows() == 0) Fail("MDN estimate error: no samples");
  if (x.cols() != model.inputs())
    Fail("MDN estimate error: inputs have {} columns, the network expects {}", x.cols(), model.inputs());
  if (t.cols() != model.outputs())
    Fail("MDN estimate error: targets have {} columns, the network has {} outputs", t.cols(), model.outputs());
  if (model.target_standardizer().scale.size() != model.outputs())
    Fail("MDN estimate error: the target standardizer is not fitted");
  target_scale_ = model.target_standardizer().scale.transpose();
  x_ = x.transpose();
  t_ = t.transpose();
}

double MdnEstimateError::Evaluate(const Eigen::VectorXd& w) const {
  GT_CHECK(w.size() == num_parameters_);
  const MdnShape shape{sizes_.kernels, sizes_.outputs, sizes_.sigma_floor};
  SingleThreadedEigen single_threaded;
  thread_local MlpActivations act;
  MdnForward(sizes_.inputs, sizes_.hidden, shape, w.data(), x_, &act);
  // Back to raw target units (a standardised difference times the column's
  // scale), so that early stopping ranks exactly as the grid selection does.
  const Eigen::MatrixXd diff = MdnMostProbableMeans(shape, act.output) - t_;
  return (target_scale_.asDiagonal() * diff).colwise().squaredNorm().mean();
}

double MdnEstimateError::EvaluateWithGradient(const Eigen::VectorXd&, Eigen::VectorXd*) const {
  Fail("MDN estimate error is a validation score only: it has no gradient");
}

}  // namespace grasptune
