// Data derived once after loading: the hierarchy rebuilt from joint names,
// which glove angle drives which joint, the skin regions of each digit and
// the palm frame.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hand/hand_model.h"
#include "hand/webxr_joints.h"
#include "util/error.h"

namespace grasptune {
namespace {

// The thumb base gets a roll about its bone axis proportional to CMC
// abduction: without it the thumb pad keeps facing the index side instead of
// turning towards the finger pads when the thumb opposes.
constexpr double kThumbRollPerAbd = 0.0;

std::string Joint(int digit, const char* segment) {
  return std::string(kDigitPrefixes[digit]) + "-" + segment;
}

}  // namespace

void HandModel::FinishLoad() {
  const int nj = int(joint_names_.size());
  parents_.assign(nj, -1);
  for (int j = 0; j < nj; ++j) {
    const std::string p = WebXrParentName(joint_names_[j]);
    if (!p.empty()) parents_[j] = JointIndex(p);
  }
  // WebXR names come parents first; joints outside the hand stay at rest.
  fk_order_.clear();
  for (const std::string& name : WebXrJointNames()) fk_order_.push_back(JointIndex(name));
  for (int j = 0; j < nj; ++j)
    if (std::find(fk_order_.begin(), fk_order_.end(), j) == fk_order_.end()) fk_order_.push_back(j);
  rest_local_.resize(nj);
  for (int j = 0; j < nj; ++j)
    rest_local_[j] = parents_[j] >= 0 ? rest_global_[parents_[j]].inverse() * rest_global_[j] : rest_global_[j];

  drive_.assign(nj, JointDrive{});
  JointDrive& cmc = drive_[JointIndex(Joint(0, "metacarpal"))];
  cmc.flex = kThumbCmcFlex;
  cmc.abd = kThumbCmcAbd;
  cmc.roll_per_abd = kThumbRollPerAbd;
  drive_[JointIndex(Joint(0, "phalanx-proximal"))].flex = kThumbMcp;
  drive_[JointIndex(Joint(0, "phalanx-distal"))].flex = kThumbIp;
  for (int f = 1; f < 5; ++f) {
    const int base = kIndexMcp + 3 * (f - 1);
    JointDrive& mcp = drive_[JointIndex(Joint(f, "phalanx-proximal"))];
    mcp.flex = base;
    mcp.abd = base + 2;
    mcp.abd_sign = f <= 2 ? 1 : -1;  // index and middle spread towards the thumb
    drive_[JointIndex(Joint(f, "phalanx-intermediate"))].flex = base + 1;
    JointDrive& dip = drive_[JointIndex(Joint(f, "phalanx-distal"))];
    dip.flex = base + 1;
    dip.flex_scale = 2.0 / 3.0;  // DIP follows PIP, as in most hand models
  }

  // Skin regions by dominant weight. A digit's vertices are those driven by
  // its angles: for the fingers the phalanges (the metacarpals sit in the
  // palm), for the thumb also its metacarpal, which CMC flexion sweeps.
  const int nv = bind_.num_vertices();
  for (int d = 0; d < kNumDigits; ++d) {
    tip_vertices_[d].clear();
    digit_vertices_[d].clear();
  }
  std::vector<int> tip_joint(kNumDigits);
  std::vector<std::vector<int>> digit_joints(kNumDigits);
  for (int d = 0; d < kNumDigits; ++d) {
    tip_joint[d] = JointIndex(Joint(d, "phalanx-distal"));
    if (d == 0) digit_joints[d] = {JointIndex(Joint(0, "metacarpal")), JointIndex(Joint(0, "phalanx-proximal")), tip_joint[d]};
    else digit_joints[d] = {JointIndex(Joint(d, "phalanx-proximal")), JointIndex(Joint(d, "phalanx-intermediate")), tip_joint[d]};
  }
  for (int v = 0; v < nv; ++v) {
    int k;
    skin_weights_.col(v).maxCoeff(&k);
    const int j = skin_joints_(k, v);
    for (int d = 0; d < kNumDigits; ++d) {
      if (j == tip_joint[d]) tip_vertices_[d].push_back(v);
      if (std::find(digit_joints[d].begin(), digit_joints[d].end(), j) != digit_joints[d].end())
        digit_vertices_[d].push_back(v);
    }
  }
  // Influence sets: which joints each digit's angles rotate (directly or
  // through the chain below them).
  std::vector<int> digit_of_joint(nj, -1);
  for (int j = 0; j < nj; ++j)
    for (int a = j; a >= 0; a = parents_[a]) {
      const int f = drive_[a].flex >= 0 ? drive_[a].flex : drive_[a].abd;
      if (f >= 0) digit_of_joint[j] = f < kIndexMcp ? 0 : 1 + (f - kIndexMcp) / 3;
    }
  for (int d = 0; d < kNumDigits; ++d) moving_vertices_[d].clear();
  palm_vertices_.clear();
  for (int v = 0; v < nv; ++v) {
    bool any = false;
    for (int d = 0; d < kNumDigits; ++d) {
      bool moves = false;
      for (int k = 0; k < 4; ++k) moves |= skin_weights_(k, v) > 0 && digit_of_joint[skin_joints_(k, v)] == d;
      if (moves) moving_vertices_[d].push_back(v);
      any |= moves;
    }
    if (!any) palm_vertices_.push_back(v);
  }

  for (int d = 0; d < kNumDigits; ++d) {
    if (tip_vertices_[d].empty())
      Fail("hand model {}: no vertex is skinned mainly to {}", path_.string(), joint_names_[tip_joint[d]]);
    // Pad centre: the most palmar vertex (local -Y) in the middle third of
    // the last segment, in the distal joint's frame (bone along local -Z).
    const Eigen::Affine3f to_local = rest_global_[tip_joint[d]].inverse();
    const float len = (rest_global_[JointIndex(Joint(d, "tip"))].translation() -
                       rest_global_[tip_joint[d]].translation()).norm();
    float best = -std::numeric_limits<float>::infinity();
    for (int v : tip_vertices_[d]) {
      const Eigen::Vector3f q = to_local * Eigen::Vector3f(bind_.positions.col(v));
      const float along = -q.z() / std::max(len, 1e-6f);
      const float score = -q.y() - 0.01f * std::abs(along - 0.6f) / 0.2f;
      if (score > best) {
        best = score;
        pad_vertex_[d] = v;
      }
    }
  }

  // Palm frame from the rest joints: centre halfway along the four finger
  // metacarpals, normal out of the palm (opposite the nail side, local +Y).
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(), back = Eigen::Vector3f::Zero();
  for (int f = 1; f < 5; ++f) {
    centre += 0.125f * (rest_global_[JointIndex(Joint(f, "metacarpal"))].translation() +
                        rest_global_[JointIndex(Joint(f, "phalanx-proximal"))].translation());
    back += rest_global_[JointIndex(Joint(f, "phalanx-proximal"))].linear().col(1);
  }
  const Eigen::Vector3f wrist = rest_global_[JointIndex("wrist")].translation();
  const Eigen::Vector3f knuckle = rest_global_[JointIndex(Joint(2, "phalanx-proximal"))].translation();
  const Eigen::Vector3f across = rest_global_[JointIndex(Joint(1, "phalanx-proximal"))].translation() -
                                 rest_global_[JointIndex(Joint(4, "phalanx-proximal"))].translation();
  palm_center_ = centre;
  finger_axis_ = (knuckle - wrist).normalized();
  Eigen::Vector3f n = across.cross(finger_axis_).normalized();
  if (n.dot(back) > 0) n = -n;
  palm_normal_ = n;
}

}  // namespace grasptune
