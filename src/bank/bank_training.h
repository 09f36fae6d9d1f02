#pragma once
// Training the modules of a bank with the paper's model selection (Table 1):
// per module, the MDN over hidden units H x kernels K (keep the highest
// validation likelihood, or by default the lowest validation error of its
// estimate) and the forward MLP over hidden units L (keep the
// lowest validation error). Every (module, grid point) is an independent job
// with its own seed derived from (seed, module, grid point); jobs run in
// parallel and the selection is made after all finish, so the result is the
// same as a serial run's whatever the thread count.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bank/module.h"
#include "features/frame_normalization.h"
#include "features/photometric_augmentation.h"

namespace grasptune {

// Training and validation data of one module: features x (N x D) and joint
// angles t (N x 16).
struct ModuleData {
  ModuleKey key;
  Eigen::MatrixXd x_train, t_train, x_val, t_val;
};

enum class SkipPath { kNone, kModule, kShared };
std::string SkipPathToString(SkipPath p);  // "none", "module", "shared"
SkipPath SkipPathFromString(const std::string& s);  // throws Error naming the known values

// Early-stopping patience of an MDN trained without the skip path.
constexpr int kLongMdnPatience = 200;

// One field of every module's data stacked row-wise, in module order
// (e.g. StackRows(data, &ModuleData::x_train): the pooled training features).
Eigen::MatrixXd StackRows(const std::vector<ModuleData>& data, Eigen::MatrixXd ModuleData::*field);

struct BankTrainOptions {
  std::vector<int> mdn_hidden{5, 7, 9};
  std::vector<int> mdn_kernels{3, 4, 5, 6, 7, 8, 9, 10};
  std::vector<int> mlp_hidden{5, 7, 9};
  TrainOptions mdn;  // optimizer, limits, patience, restarts (seed is overridden per job)
  TrainOptions mlp;
  // Keep the MDN grid point with the lowest validation error of its estimate
  // (true) or, as the paper, the highest validation likelihood (false).
  bool select_mdn_by_estimate = true;
  // The inverse models' linear skip path (the MDN is trained on what it
  // leaves, t - skip(x)): kShared, a ridge map on the pooled training frames
  // of all modules, then per module the same map corrected by a ridge fit on
  // the module's own frames, shrunk towards the shared one (both penalties
  // chosen on validation frames); kModule, a ridge map on the module's frames
  // alone; kNone, the paper's MDN alone.
  SkipPath mdn_skip = SkipPath::kShared;
  // Every frame brought to the canonical framing and intensity before
  // features, in training and estimation (features/frame_normalization.h);
  // disabled: raw frames, as the paper.
  FrameNormalizationOptions normalization;  // enabled by the constructor
  // Training and validation frames blurred, noised or brightened at random
  // before the normalisation (features/photometric_augmentation.h); test
  // frames never are. Disabled: frames as rendered, as the paper.
  PhotometricAugmentation augmentation;  // enabled by the constructor
  // Features D of a bank whose spec does not set one (BankSpec::components
  // 0): 50 here, the paper's 30 in preset paper (the departure features-50).
  int default_components = 50;
  uint64_t seed = 1;
  int threads = 0;  // 0: OpenMP's default
  // false: no forward models (their grid is not trained; each module's
  // forward stays empty), for callers that use the inverse models alone
  // (global-mdn). Every job has its own seed, so the inverse models are the
  // same either way. Not in ToJson: a bank needs its forward models.
  bool train_forward = true;
  BankTrainOptions();
  // One grid point per network (H=9, K=4, L=9): smoke tests, not the paper.
  void UseQuickGrid();
  bool IsValid(std::string* error) const;
  nlohmann::json ToJson() const;
};

struct BankTrainSummary {
  int modules = 0, jobs = 0;
  double seconds = 0;
  std::vector<std::string> module_reports;  // one line per module
  std::string BriefReport() const;
};

// `progress(done, total)` after each finished job (may be null; called from
// worker threads, serialised).
std::vector<Module> TrainModules(const std::vector<ModuleData>& data, const BankTrainOptions& options,
                                 BankTrainSummary* summary = nullptr,
                                 const std::function<void(long, long)>& progress = nullptr);

// One line: "PG@0: MDN H=9 K=4 (val NLL -12.3, 210 it), forward L=7 (val MSE 0.41), 300/300 frames".
std::string ModuleReport(const Module& m);

}  // namespace grasptune
