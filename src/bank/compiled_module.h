#pragma once
// A module's two networks flattened into float matrices for estimation, with
// the input and target standardisations folded into the weights, so an image
// costs a handful of small dense layers and no allocation. Each image is
// evaluated on its own in a fixed order of operations (fused multiply-adds,
// k ascending), so its result is the same bytes whatever the batch it came
// in, the thread count or its place in memory.
// Training keeps the double-precision Mdn/Mlp; this is only their evaluator.
#include <Eigen/Core>

#include "bank/module.h"
#include "pose/angles.h"

namespace grasptune {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Scratch reused across calls (one per thread).
struct ModuleScratch {
  RowMatrixF hidden, logits, poses, forward_hidden, expected;
};

class CompiledModule {
 public:
  // Checks that the networks fit together (MDN inputs = MLP outputs = D,
  // MDN outputs = MLP inputs = 16); throws Error naming the module otherwise.
  explicit CompiledModule(const Module& m);
  int dims() const { return dims_; }
  // features: n x D (row-major, raw feature units). Writes n x 16 candidate
  // poses (the mean of the most probable kernel, degrees) and n squared
  // errors ||x - forward(t)||^2.
  // This is the reference: estimation runs ModuleGroup (bank/module_group.h),
  // eight modules side by side, which gives the same bytes.
  void Evaluate(const float* features, int n, float* poses, int pose_stride, float* errors,
                int error_stride, ModuleScratch& s) const;

 private:
  friend class ModuleGroup;
  int dims_ = 0, hidden_ = 0, kernels_ = 0, forward_hidden_ = 0;
  RowMatrixF w1_, wl_, wm_, f1_, f2_;  // D x H, H x K, H x (16 K), 16 x L, L x D
  RowMatrixF skip_;                    // D x 16, or empty without a skip path
  Eigen::RowVectorXf pose_min_, pose_max_;  // the candidates' clamp (empty: none)
  Eigen::RowVectorXf b1_, bl_, bm_, c1_, c2_;
};

}  // namespace grasptune
