#include "bank/module_group.h"

#include <algorithm>

#include "bank/lanes.h"
#include "bank/module_group_run.h"
#include "util/error.h"

namespace grasptune {

// The module of a lane: module lane % width_, module 0 past the modules.
const CompiledModule& ModuleGroup::LaneModule(const std::vector<const CompiledModule*>& ms, int lane) const {
  const int j = lane % width_;
  return *ms[j < int(ms.size()) ? j : 0];
}

// One matrix (or row vector) of every lane's module, interleaved by lane.
template <class Matrix>
std::vector<float> ModuleGroup::Interleave(const std::vector<const CompiledModule*>& ms,
                                           Matrix CompiledModule::*member) const {
  const size_t count = size_t((ms[0]->*member).size());
  std::vector<float> out(count * lanes::kLanes);
  for (int j = 0; j < lanes::kLanes; ++j) {
    const float* m = (LaneModule(ms, j).*member).data();
    for (size_t e = 0; e < count; ++e) out[e * lanes::kLanes + j] = m[e];
  }
  return out;
}

// One matrix of every lane's module, one after the other.
template <class Matrix>
std::vector<float> ModuleGroup::Concatenate(const std::vector<const CompiledModule*>& ms,
                                            Matrix CompiledModule::*member) const {
  std::vector<float> out;
  for (int j = 0; j < lanes::kLanes; ++j) {
    const auto& a = LaneModule(ms, j).*member;
    out.insert(out.end(), a.data(), a.data() + a.size());
  }
  return out;
}

bool ModuleGroup::SameShape(const CompiledModule& a, const CompiledModule& b) {
  return a.dims_ == b.dims_ && a.hidden_ == b.hidden_ && a.kernels_ == b.kernels_ &&
         a.forward_hidden_ == b.forward_hidden_ && (a.skip_.size() > 0) == (b.skip_.size() > 0) &&
         (a.pose_min_.size() > 0) == (b.pose_min_.size() > 0);
}

ModuleGroup::ModuleGroup(const std::vector<const CompiledModule*>& ms) {
  if (ms.empty() || int(ms.size()) > kMaxModules)
    Fail("module group: {} modules (1 to {} share a group)", ms.size(), kMaxModules);
  for (const CompiledModule* m : ms)
    if (!SameShape(*ms[0], *m)) Fail("module group: modules of different shapes cannot share a group");
  const CompiledModule& m0 = *ms[0];
  size_ = int(ms.size());
  while (width_ / 2 >= size_) width_ /= 2;
  dims_ = m0.dims_;
  hidden_ = m0.hidden_;
  kernels_ = m0.kernels_;
  forward_hidden_ = m0.forward_hidden_;
  skip_ = m0.skip_.size() > 0;
  clamp_ = m0.pose_min_.size() > 0;
  w1_ = Interleave(ms, &CompiledModule::w1_);
  b1_ = Interleave(ms, &CompiledModule::b1_);
  wl_ = Interleave(ms, &CompiledModule::wl_);
  bl_ = Interleave(ms, &CompiledModule::bl_);
  wm_ = Concatenate(ms, &CompiledModule::wm_);
  bm_ = Concatenate(ms, &CompiledModule::bm_);
  if (skip_) skip_w_ = Interleave(ms, &CompiledModule::skip_);
  if (clamp_) {
    pose_min_ = Interleave(ms, &CompiledModule::pose_min_);
    pose_max_ = Interleave(ms, &CompiledModule::pose_max_);
  }
  f1_ = Interleave(ms, &CompiledModule::f1_);
  c1_ = Interleave(ms, &CompiledModule::c1_);
  f2_ = Interleave(ms, &CompiledModule::f2_);
  c2_ = Interleave(ms, &CompiledModule::c2_);
}

void ModuleGroup::Evaluate(const float* features, int n, float* poses, int pose_stride, float* errors,
                           int error_stride, GroupScratch& s) const {
  EvaluateIn<lanes::FastLanes>(features, n, poses, pose_stride, errors, error_stride, s);
}

ModuleGroups::ModuleGroups(const std::vector<CompiledModule>& modules) : modules_(int(modules.size())) {
  for (size_t j = 0; j < modules.size();) {
    std::vector<const CompiledModule*> run{&modules[j]};
    while (j + run.size() < modules.size() && int(run.size()) < ModuleGroup::kMaxModules &&
           ModuleGroup::SameShape(modules[j], modules[j + run.size()]))
      run.push_back(&modules[j + run.size()]);
    first_.push_back(int(j));
    groups_.emplace_back(run);
    j += run.size();
  }
}

void ModuleGroups::Evaluate(const float* features, int n, float* poses, float* errors, GroupScratch& s) const {
  for (size_t g = 0; g < groups_.size(); ++g) {
    const int j = first_[g];
    groups_[g].Evaluate(features, n, poses + j * kNumAngles, modules_ * kNumAngles, errors + j, modules_, s);
  }
}

}  // namespace grasptune