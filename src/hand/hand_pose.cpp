// Forward kinematics and linear blend skinning. This runs for every frame of
// every data set, so it avoids per-vertex allocation and works in float.
#include <Eigen/Geometry>
#include <cmath>

#include "hand/hand_model.h"
#include "util/error.h"

namespace grasptune {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

std::vector<Eigen::Affine3f> HandModel::JointTransforms(const JointAngles& angles) const {
  std::vector<Eigen::Affine3f> g(joint_names_.size());
  for (int j : fk_order_) {
    const JointDrive& d = drive_[j];
    const double flex = d.flex >= 0 ? angles[d.flex] * d.flex_scale : 0.0;
    const double abd = d.abd >= 0 ? angles[d.abd] : 0.0;
    // Applied in the joint's rest frame: abduction about the (possibly
    // flexed) bone's sideways axis first, then flexion about -X, then roll.
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(d.abd_sign * abd * kDegToRad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(-flex * kDegToRad, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(d.roll_per_abd * abd * kDegToRad, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    Eigen::Affine3f local = rest_local_[j];
    local.linear() = local.linear() * r.cast<float>();
    g[j] = parents_[j] >= 0 ? g[parents_[j]] * local : local;
  }
  return g;
}

void HandModel::SkinMatrices(const JointAngles& angles, std::vector<Eigen::Matrix4f>& out) const {
  const std::vector<Eigen::Affine3f> g = JointTransforms(angles);
  out.resize(g.size());
  for (size_t j = 0; j < g.size(); ++j) out[j] = (g[j] * inverse_bind_[j]).matrix();
}

namespace {

// Weighted sum of the vertex's (up to 4) skinning matrices.
inline Eigen::Matrix4f Blend(const std::vector<Eigen::Matrix4f>& m, const int* joints, const float* w) {
  Eigen::Matrix4f a = w[0] * m[joints[0]];
  for (int k = 1; k < 4; ++k)
    if (w[k] != 0) a.noalias() += w[k] * m[joints[k]];
  return a;
}

}  // namespace

void HandModel::PoseInto(const JointAngles& angles, TriangleMesh& out) const {
  std::vector<Eigen::Matrix4f> m;
  SkinMatrices(angles, m);
  const int nv = bind_.num_vertices();
  out.positions.resize(3, nv);
  out.normals.resize(3, nv);
  out.triangles = bind_.triangles;
  for (int v = 0; v < nv; ++v) {
    const Eigen::Matrix4f a = Blend(m, &skin_joints_(0, v), &skin_weights_(0, v));
    out.positions.col(v) = a.topLeftCorner<3, 3>() * bind_.positions.col(v) + a.topRightCorner<3, 1>();
    // The blended linear part is close to a rotation (no scaling joints), so
    // it maps normals well enough once renormalised.
    out.normals.col(v) = (a.topLeftCorner<3, 3>() * bind_.normals.col(v)).normalized();
  }
}

TriangleMesh HandModel::Pose(const JointAngles& angles) const {
  TriangleMesh out;
  PoseInto(angles, out);
  return out;
}

void HandModel::PoseVertices(const JointAngles& angles, const std::vector<int>& ids,
                             Eigen::Matrix3Xf& out) const {
  std::vector<Eigen::Matrix4f> m;
  SkinMatrices(angles, m);
  out.resize(3, Eigen::Index(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) {
    const int v = ids[i];
    GT_CHECK(v >= 0 && v < bind_.num_vertices());
    const Eigen::Matrix4f a = Blend(m, &skin_joints_(0, v), &skin_weights_(0, v));
    out.col(Eigen::Index(i)) = a.topLeftCorner<3, 3>() * bind_.positions.col(v) + a.topRightCorner<3, 1>();
  }
}

}  // namespace grasptune
