#pragma once
// One candidate-hand-configuration module CHC_ij of the paper: tuned to one
// grasp class and one viewpoint, an inverse MDN (features -> most probable
// pose) and a forward MLP (pose -> expected features), plus the model
// selection that chose their sizes and how they were trained.
#include <string>
#include <vector>

#include "nn/linear_map.h"
#include "nn/mdn.h"
#include "nn/mlp.h"

namespace grasptune {

struct ModuleKey {
  std::string grasp_class;
  double azimuth_deg = 0;
  double elevation_deg = 0;
  std::string Label() const;  // "PG@-20" (elevation appended when non-zero: "PG@-20/10")
  bool operator==(const ModuleKey& o) const;
};

// One point of the model-selection grid and its validation score.
struct GridResult {
  int hidden = 0;
  int kernels = 0;  // MDN only (0 for the forward MLP)
  // MDN: mean squared error of the estimate, or mean NLL (lower = higher
  // likelihood) with select_mdn_by_estimate off; MLP: mean squared error.
  double validation_score = 0;
  int iterations = 0;
  double seconds = 0;
};

struct ModuleSelection {
  std::vector<GridResult> mdn_grid, mlp_grid;  // every point tried, in grid order
  int mdn_choice = -1, mlp_choice = -1;        // index of the kept point in each grid
  TrainingSummary mdn_summary, mlp_summary;    // of the kept networks
  int train_frames = 0, validation_frames = 0;
};

struct Module {
  ModuleKey key;
  // The inverse model: features (D) -> joint angles (16). Its kernel means are
  // skip(x) + the MDN's means when `skip` is fitted (a linear skip-layer path,
  // the MDN then models the residual t - skip(x)); the MDN's alone otherwise.
  LinearMap skip;
  Mdn inverse;
  // Each candidate angle is clamped to [pose_min, pose_max] (1 x 16, the
  // range of the module's training poses) when these are set: a linear skip
  // path extrapolates without bound on features unlike its training frames
  // (an unseen view); the MDN's means alone stay near its training targets.
  Eigen::RowVectorXd pose_min, pose_max;
  Mlp forward;  // joint angles (16) -> features (D)
  ModuleSelection selection;
};

// Which kernel of the inverse model's mixture gives the candidate: the one of
// largest prior (the paper's "most probable branch"; the default everywhere)
// or the one of largest prior / sigma^c (Bishop 1994, eq. 48).
enum class MdnReadout { kLargestPrior, kHighestPeak };
const char* MdnReadoutName(MdnReadout r);  // "prior", "peak"

// The module's candidate poses (N x 16, degrees) for raw features x (N x D):
// the mean of the chosen kernel of the inverse model (plus the skip path),
// clamped to the module's pose range.
Eigen::MatrixXd ModuleCandidates(const Module& m, const Eigen::MatrixXd& x,
                                 MdnReadout readout = MdnReadout::kLargestPrior);
// Clamps each row of poses (N x 16) to the module's pose range, if it has one.
void ClampToPoseRange(const Module& m, Eigen::MatrixXd* poses);

}  // namespace grasptune
