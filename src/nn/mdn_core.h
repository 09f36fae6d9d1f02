#pragma once
// The one definition of the MDN in double precision, over a batch with
// samples as columns: the forward pass (MdnForward), the layout of its
// outputs (MdnShape), the choice of the most probable kernel, and the error at
// the outputs. Mdn's predictions, MdnLoss (training) and MdnEstimateError
// (early stopping) all go through these; the only other evaluator is
// bank/compiled_module.cpp, the per-image float version for estimation, which
// takes the layout and the kernel choice from here and is tested equal to
// Mdn::PredictMostProbable (tests/bank/compiled_module_test.cpp).
#include <Eigen/Core>

#include "nn/mlp_core.h"

namespace grasptune {

// Output rows (nn/mdn.h): K mixing logits, K width activations, K means of
// `outputs` values each.
struct MdnShape {
  int kernels = 0, outputs = 0;
  double sigma_floor = 0;
  int rows() const { return kernels * (2 + outputs); }
  int logit_row(int j) const { return j; }
  int width_row(int j) const { return kernels + j; }
  int mean_row(int j) const { return 2 * kernels + j * outputs; }
};

// z: inputs x N, standardised. act->output: shape.rows() x N activations.
void MdnForward(int inputs, int hidden, const MdnShape& shape, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& z,
                MlpActivations* act);

// The most probable kernel of one sample: the largest mixing logit (the
// largest prior), the lowest kernel on ties.
template <typename T>
int MostProbableKernel(const T* logits, int kernels) {
  int best = 0;
  for (int k = 1; k < kernels; ++k)
    if (logits[k] > logits[best]) best = k;
  return best;
}

// y: activations (shape.rows() x N, layout in nn/mdn.h); t: targets (outputs x N).
// Returns the summed negative log-likelihood; with dy, writes dE/dy (same
// shape as y).
double MdnOutputLoss(const MdnShape& shape, const Eigen::MatrixXd& y, const Eigen::Ref<const Eigen::MatrixXd>& t,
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
