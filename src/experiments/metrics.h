#pragma once
// The paper's error measures over test frames, per (class, viewpoint) set:
//   E_NORM = ||t - t_hat|| in degrees (mean and population standard deviation);
//   RMS    = sum ||t - t_hat||^2 / sum ||t - t_bar||^2, t_bar the set's mean pose;
//   MAE    = mean |t_i - t_hat_i| over frames and the 16 angles, degrees (what
//            a user reads; not a figure of the paper);
//   ACTION = % of the set's actions whose frames select the true class in the
//            majority (methods that select a module; a tie counts as wrong);
//   E_SEL  = % of frames whose own module (same class and view) did not give
//            the lowest error; undefined when the set has no own module.
// Also per-joint RMSE and the selection confusion matrix.
#include <optional>
#include <string>
#include <vector>

#include "pose/angles.h"

namespace grasptune {

// One estimated test frame.
struct Prediction {
  int action = 0, frame = 0;
  std::string true_class;
  double true_view = 0;  // azimuth, degrees
  std::string selected_class;
  double selected_view = 0;
  JointAngles truth = JointAngles::Zero(), estimate = JointAngles::Zero();
};

bool SameView(double a, double b);  // equal to 1e-6 degrees

struct GroupMetrics {
  std::string grasp_class;
  double view = 0;
  bool all_views = false;  // a row of every view of its class (ComputeMetricsPerClass); `view` is then 0
  int frames = 0;
  double rms = 0;
  double enorm_mean = 0, enorm_std = 0;
  double mae_deg = 0;
  std::optional<double> esel_pct;  // empty where E_SEL does not apply
  std::optional<double> action_class_pct;  // empty where the method selects no module
  JointAngles joint_rmse = JointAngles::Zero();
};

// Metrics of one set. `esel_applies`: the bank has a module for this set.
// Throws Error on an empty set.
GroupMetrics ComputeGroupMetrics(const std::vector<Prediction>& set, bool esel_applies);

// Groups predictions by (true class, true view), ordered by class (in order of
// first appearance) then by view ascending. `has_own_module(class, view)`
// says whether E_SEL applies to a group.
template <typename HasModule>
std::vector<GroupMetrics> ComputeMetrics(const std::vector<Prediction>& predictions,
                                         HasModule has_own_module);

// One row per class (in order of first appearance) over all its views, E_SEL
// not applying (test views without modules: ANY-VIEW).
std::vector<GroupMetrics> ComputeMetricsPerClass(const std::vector<Prediction>& predictions);

struct ConfusionMatrix {
  std::vector<std::string> true_labels, selected_labels;  // "PG@0", ...
  std::vector<std::vector<int>> counts;                    // [true][selected]
};
ConfusionMatrix SelectionConfusion(const std::vector<Prediction>& predictions);
std::string ViewLabel(const std::string& grasp_class, double view);  // "PG@-20"

// --- implementation of the template ---
std::vector<std::vector<Prediction>> GroupPredictions(const std::vector<Prediction>& predictions);

template <typename HasModule>
std::vector<GroupMetrics> ComputeMetrics(const std::vector<Prediction>& predictions,
                                         HasModule has_own_module) {
  std::vector<GroupMetrics> out;
  for (const auto& group : GroupPredictions(predictions)) {
    const Prediction& p = group.front();
    out.push_back(ComputeGroupMetrics(group, has_own_module(p.true_class, p.true_view)));
  }
  return out;
}

}  // namespace grasptune
