#pragma once
// The MDN error at the network outputs, over a batch with samples as columns.
#include <Eigen/Core>

namespace grasptune {

struct MdnShape {
  int kernels = 0, outputs = 0;
  double sigma_floor = 0;
  int rows() const { return kernels * (2 + outputs); }
};

// y: activations (shape.rows() x N, layout in nn/mdn.h); t: targets (outputs x N).
// Returns the summed negative log-likelihood; with dy, writes dE/dy (same
// shape as y).
double MdnOutputLoss(const MdnShape& shape, const Eigen::MatrixXd& y, const Eigen::MatrixXd& t,
                     Eigen::MatrixXd* dy);

// Mixing coefficients (K x N) and widths (K x N) from the activations.
Eigen::MatrixXd MdnPriors(const MdnShape& shape, const Eigen::MatrixXd& y);
Eigen::MatrixXd MdnSigmas(const MdnShape& shape, const Eigen::MatrixXd& y);

// The paper's estimate, "the central value of the most probable branch": for
// each column of y, the mean of the kernel with the largest mixing logit (the
// largest logit is the largest prior; ties go to the lowest kernel). Returns
// outputs x N, in the units of the means (standardised target space).
Eigen::MatrixXd MdnMostProbableMeans(const MdnShape& shape, const Eigen::MatrixXd& y);

}  // namespace grasptune
