#pragma once
// How sure an estimate is, from the selected module's mixture. The estimate
// itself is the mean of the most probable kernel; its spread is read off the
// same mixture, in the double-precision MDN (the fast float path in
// compiled_module.cpp is left as it is, so estimates stay the same bytes).
//   kernel SD   sigma_k * scale_d of that most probable kernel k: how wide the
//               candidate the estimate is; the default.
//   mixture SD  sqrt(sum_k p_k (sigma_k^2 scale_d^2 + (mu_kd - m_d)^2)) with
//               m_d = sum_k p_k mu_kd: the whole mixture's spread, which also
//               counts other poses the image could be (ambiguity).
// Degrees, per angle.
#include <vector>

#include <Eigen/Core>

#include "bank/compiled_module.h"
#include "nn/mdn.h"

namespace grasptune {

struct MixtureMoments {
  Eigen::MatrixXd kernel_sd;   // N x outputs
  Eigen::MatrixXd mixture_sd;  // N x outputs
  std::vector<int> most_probable;  // N, the kernel of highest prior
};
// x: raw inputs, N x mdn.inputs().
// With a module, each kernel's mean is the module's (the skip path added,
// clamped to its pose range), as the estimate is.
MixtureMoments ComputeMixtureMoments(const Mdn& mdn, const Eigen::MatrixXd& x, const Module* module = nullptr);

class ModuleBank;
struct Estimates;

// The selected module's mixture for every image of an estimate (also under
// --soft, where the angles combine all modules but the SDs are the selected
// module's). Mixtures of modules with fewer kernels than the largest are
// padded with zero priors.
struct EstimateUncertainty {
  RowMatrixF kernel_sd, mixture_sd;  // N x 16, degrees
  int max_kernels = 0;               // K of the largest selected mixture
  // Only with `with_mixture`: N x K priors, N x K x 16 means and SDs (degrees).
  std::vector<float> priors, means, sds;
};
EstimateUncertainty ComputeUncertainty(const ModuleBank& bank, const Estimates& estimates, bool with_mixture = false);

}  // namespace grasptune
