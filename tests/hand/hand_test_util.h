#pragma once
// Shared helpers for the hand tests: one loaded default hand per process.
#include <Eigen/Core>
#include <vector>

#include "hand/hand_model.h"

namespace grasptune {

inline const HandModel& TestHand() {
  static const HandModel hand = HandModel::LoadDefault();
  return hand;
}

inline Eigen::Vector3f Centroid(const Eigen::Matrix3Xf& pts) { return pts.rowwise().mean(); }

inline Eigen::Vector3f TipCentroid(const HandModel& h, Digit d, const JointAngles& a) {
  Eigen::Matrix3Xf p;
  h.PoseVertices(a, h.DigitTipVertices(d), p);
  return Centroid(p);
}

}  // namespace grasptune
