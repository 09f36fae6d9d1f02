#include "bank/uncertainty.h"

#include <algorithm>
#include <cmath>

#include "bank/module_bank.h"
#include "util/error.h"

namespace grasptune {

namespace {

// Kernel means as the module's candidates: skip(x) added, clamped to the pose range.
void ModuleMeans(const Module& module, const Eigen::MatrixXd& x, Mixture* mix) {
  if (!module.skip.empty()) {
    const Eigen::MatrixXd shift = module.skip.Apply(x);
    for (auto& m : mix->means) m += shift;
  }
  for (auto& m : mix->means) ClampToPoseRange(module, &m);
}

}  // namespace

MixtureMoments ComputeMixtureMoments(const Mdn& mdn, const Eigen::MatrixXd& x, const Module* module) {
  Mixture mix = mdn.PredictMixture(x);
  if (module) ModuleMeans(*module, x, &mix);
  const Eigen::RowVectorXd& scale = mdn.target_standardizer().scale;
  const int n = int(x.rows()), k = mdn.kernels(), dof = mdn.outputs();
  MixtureMoments m;
  m.kernel_sd.resize(n, dof);
  m.mixture_sd.resize(n, dof);
  m.most_probable.resize(n);
  for (int i = 0; i < n; ++i) {
    int best = 0;
    for (int j = 1; j < k; ++j)
      if (mix.priors(i, j) > mix.priors(i, best)) best = j;
    m.most_probable[i] = best;
    for (int d = 0; d < dof; ++d) {
      m.kernel_sd(i, d) = mix.sigmas(i, best) * scale[d];
      double mean = 0;
      for (int j = 0; j < k; ++j) mean += mix.priors(i, j) * mix.means[j](i, d);
      double var = 0;
      for (int j = 0; j < k; ++j) {
        const double s = mix.sigmas(i, j) * scale[d], dev = mix.means[j](i, d) - mean;
        var += mix.priors(i, j) * (s * s + dev * dev);
      }
      m.mixture_sd(i, d) = std::sqrt(var);
    }
  }
  return m;
}

EstimateUncertainty ComputeUncertainty(const ModuleBank& bank, const Estimates& e, bool with_mixture) {
  const int n = e.size();
  GT_CHECK(e.features.rows() == n);
  EstimateUncertainty u;
  u.kernel_sd.resize(n, kNumAngles);
  u.mixture_sd.resize(n, kNumAngles);
  for (int i = 0; i < n; ++i) u.max_kernels = std::max(u.max_kernels, bank.modules()[e.selected[i]].inverse.kernels());
  const size_t kmax = size_t(u.max_kernels);
  if (with_mixture) {
    u.priors.assign(size_t(n) * kmax, 0.0f);
    u.means.assign(size_t(n) * kmax * kNumAngles, 0.0f);
    u.sds.assign(size_t(n) * kmax * kNumAngles, 0.0f);
  }
  // One batch per selected module.
  for (int mi = 0; mi < bank.num_modules(); ++mi) {
    std::vector<int> rows;
    for (int i = 0; i < n; ++i)
      if (e.selected[i] == mi) rows.push_back(i);
    if (rows.empty()) continue;
    const Module& module = bank.modules()[mi];
    const Mdn& mdn = module.inverse;
    Eigen::MatrixXd x(rows.size(), e.features.cols());
    for (size_t r = 0; r < rows.size(); ++r) x.row(r) = e.features.row(rows[r]).cast<double>();
    const MixtureMoments m = ComputeMixtureMoments(mdn, x, &module);
    Mixture mix;
    if (with_mixture) {
      mix = mdn.PredictMixture(x);
      ModuleMeans(module, x, &mix);
    }
    const Eigen::RowVectorXd& scale = mdn.target_standardizer().scale;
    for (size_t r = 0; r < rows.size(); ++r) {
      const int i = rows[r];
      u.kernel_sd.row(i) = m.kernel_sd.row(r).cast<float>();
      u.mixture_sd.row(i) = m.mixture_sd.row(r).cast<float>();
      if (!with_mixture) continue;
      for (int j = 0; j < mdn.kernels(); ++j) {
        u.priors[size_t(i) * kmax + j] = float(mix.priors(r, j));
        for (int d = 0; d < kNumAngles; ++d) {
          const size_t at = (size_t(i) * kmax + j) * kNumAngles + d;
          u.means[at] = float(mix.means[j](r, d));
          u.sds[at] = float(mix.sigmas(r, j) * scale[d]);
        }
      }
    }
  }
  return u;
}

}  // namespace grasptune
