#include "nn/mdn.h"
#include "nn/mlp_core.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {

MdnEstimateError::MdnEstimateError(const Mdn& model, Eigen::MatrixXd x, Eigen::MatrixXd t) : model_(model) {
  if (x.rows() != t.rows()) Fail("MDN estimate error: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.cols() != model.inputs())
    Fail("MDN estimate error: inputs have {} columns, the network expects {}", x.cols(), model.inputs());
  if (t.cols() != model.outputs())
    Fail("MDN estimate error: targets have {} columns, the network has {} outputs", t.cols(), model.outputs());
  x_ = x.transpose();
  t_ = t.transpose();
}

int MdnEstimateError::num_parameters() const { return model_.num_parameters(); }

double MdnEstimateError::Evaluate(const Eigen::VectorXd& w) const {
  GT_CHECK(w.size() == model_.num_parameters());
  const int k = model_.kernels(), dof = model_.outputs();
  SingleThreadedEigen single_threaded;
  thread_local MlpActivations act;
  MlpForward({model_.inputs(), model_.hidden(), k * (2 + dof)}, w.data(), x_, &act);
  double sum = 0;
  for (Eigen::Index n = 0; n < act.output.cols(); ++n) {
    Eigen::Index best;
    act.output.col(n).head(k).maxCoeff(&best);  // the largest logit is the largest prior
    sum += (act.output.col(n).segment(2 * k + best * dof, dof) - t_.col(n)).squaredNorm();
  }
  return sum;
}

double MdnEstimateError::EvaluateWithGradient(const Eigen::VectorXd&, Eigen::VectorXd*) const {
  Fail("MDN estimate error is a validation score only: it has no gradient");
}

}  // namespace grasptune
