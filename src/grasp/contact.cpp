// Contact measurements on the skinned mesh (vertices, not tip joints, which
// sit 10-13 mm inside the fingertips).
#include <algorithm>
#include <limits>

#include "grasp/action.h"

namespace grasptune {

ContactReport MeasureContact(const HandModel& hand, const JointAngles& angles, const GraspObject& object) {
  const TriangleMesh m = hand.Pose(angles);
  ContactReport r;
  std::vector<double> sd(m.num_vertices());
  double deepest = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    sd[v] = object.SignedDistance(m.positions.col(v).cast<double>());
    deepest = std::min(deepest, sd[v]);
  }
  r.max_penetration_mm = -deepest * 1000;
  for (int d = 0; d < kNumDigits; ++d) {
    double g = std::numeric_limits<double>::infinity();
    for (int v : hand.DigitVertices(Digit(d))) g = std::min(g, sd[v]);
    r.gap_mm[d] = g * 1000;
  }
  return r;
}

double GripApertureMm(const HandModel& hand, const JointAngles& angles) {
  Eigen::Matrix3Xf p;
  hand.PoseVertices(angles, {hand.PadVertex(Digit::kThumb), hand.PadVertex(Digit::kIndex)}, p);
  return double((p.col(0) - p.col(1)).norm()) * 1000;
}

}  // namespace grasptune
