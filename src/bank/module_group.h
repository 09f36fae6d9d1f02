#pragma once
// Up to eight compiled modules of one shape evaluated side by side, a module
// per SIMD lane: the image's features are broadcast to every lane, each lane
// reads its own module's weights. The candidate pose (the mean of each
// module's own most probable kernel, the skip path and the clamp) is computed
// module by module, eight angles per vector, and transposed into lanes for
// the forward models. Every lane does exactly the operations of
// CompiledModule::Evaluate, in its order (fused multiply-adds, k ascending,
// the same tanh), so a candidate and its error are the same bytes as the
// one-module reference's, whatever the batch, the group or the thread.
// One image costs the same as a batch of them per image: this is what makes
// single images fast.
// A group of at most four modules packs samples into the lanes as well: with
// w = 1, 2 or 4 (the group's size rounded up to a power of two), lane j
// holds module j % w of sample j / w, so 8 / w samples share one pass (the
// last group of 18 modules, 2 of them, costs a quarter of a full group per
// sample instead of as much). Each lane still does the reference's
// operations, reading its own sample's features instead of a broadcast.
#include <vector>

#include "bank/compiled_module.h"

namespace grasptune {

struct GroupScratch {
  std::vector<float> hidden, logits, poses, by_module, forward_hidden, expected, lane_features;
};

class ModuleGroup {
 public:
  static constexpr int kMaxModules = 8;
  // Whether two modules can share a group: the same layer sizes, and both
  // with (or both without) a skip path and a pose clamp.
  static bool SameShape(const CompiledModule& a, const CompiledModule& b);
  // 1..kMaxModules modules of one shape (SameShape); throws Error otherwise.
  explicit ModuleGroup(const std::vector<const CompiledModule*>& modules);
  int size() const { return size_; }
  int dims() const { return dims_; }
  // Samples per pass: 8 / w for a group of w <= 4 lanes per sample, else 1.
  int samples_per_pass() const { return kMaxModules / width_; }

  // Like CompiledModule::Evaluate for every module at once. Module j's
  // candidate for sample i goes to poses + i * pose_stride + j * 16, its
  // error to errors + i * error_stride + j.
  void Evaluate(const float* features, int n, float* poses, int pose_stride, float* errors, int error_stride,
                GroupScratch& s) const;
  // Evaluate in the given lanes (bank/lanes.h): Evaluate is
  // EvaluateIn<lanes::FastLanes>. Defined in bank/module_group_run.h, which
  // a caller of other lanes includes (the tests run lanes::PortableLanes,
  // whose bytes are the same).
  template <class Lanes>
  void EvaluateIn(const float* features, int n, float* poses, int pose_stride, float* errors, int error_stride,
                  GroupScratch& s) const;

 private:
  // S passes from pass i on (a pass: one sample, or samples_per_pass()
  // of them when kPacked).
  template <class Lanes, int S, bool kPacked>
  void Step(const float* features, int n, int i, float* poses, int pose_stride, GroupScratch& s) const;
  template <class Matrix>
  std::vector<float> Interleave(const std::vector<const CompiledModule*>& ms, Matrix CompiledModule::*member) const;
  template <class Matrix>
  std::vector<float> Concatenate(const std::vector<const CompiledModule*>& ms, Matrix CompiledModule::*member) const;
  const CompiledModule& LaneModule(const std::vector<const CompiledModule*>& ms, int lane) const;
  template <class Lanes, bool kPacked>
  void Run(const float* features, int n, float* poses, int pose_stride, float* errors, int error_stride,
           GroupScratch& s) const;
  int size_ = 0, dims_ = 0, hidden_ = 0, kernels_ = 0, forward_hidden_ = 0;
  int width_ = kMaxModules;  // lanes per sample (w above)
  bool skip_ = false, clamp_ = false;
  // The layers evaluated in lanes, each matrix of CompiledModule (in x out,
  // row-major) with a module per lane: element (r, c) of lane j's module at
  // [(r * cols + c) * 8 + j]; vectors likewise at [c * 8 + j]. Lane j holds
  // module j % width_, or module 0 where that is past size().
  std::vector<float> w1_, b1_, wl_, bl_, f1_, c1_, f2_, c2_;
  // The candidate's layers, module after module, each as CompiledModule
  // holds it: wm (H x 16 K), bm (16 K), skip (D x 16), pose_min, pose_max (16).
  std::vector<float> wm_, bm_, skip_w_, pose_min_, pose_max_;
};

// A bank's modules as groups: runs of up to kMaxModules of one shape, in
// module order.
class ModuleGroups {
 public:
  ModuleGroups() = default;
  explicit ModuleGroups(const std::vector<CompiledModule>& modules);
  int num_modules() const { return modules_; }
  bool empty() const { return modules_ == 0; }
  // Every module's candidates and errors for n samples: module j's candidate
  // for sample i at poses + i * 16 M + j * 16 (M = num_modules()), its error
  // at errors + i * M + j.
  void Evaluate(const float* features, int n, float* poses, float* errors, GroupScratch& s) const;

 private:
  std::vector<ModuleGroup> groups_;
  std::vector<int> first_;  // group g holds modules first_[g] .. + size() - 1
  int modules_ = 0;
};

}  // namespace grasptune
