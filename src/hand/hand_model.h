#pragma once
// A skinned hand loaded from any glTF 2.0 file whose joints use the WebXR hand
// joint names. The hierarchy is rebuilt from the names (the default file stores
// none). Posing: forward kinematics from the 16 glove angles, then linear blend
// skinning with up to 4 influences per vertex.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "pose/angles.h"
#include "hand/mesh.h"

namespace grasptune {

enum class Digit : int { kThumb = 0, kIndex, kMiddle, kRing, kPinky };
inline constexpr int kNumDigits = 5;

class HandModel {
 public:
  // Throws Error naming the file: missing, not glTF, no skin, joints missing.
  static HandModel Load(const std::filesystem::path& path);
  // $GRASPTUNE_HAND if set, else data/hand/right.glb beside the executable's
  // parent directory, the build tree's source folder or the install prefix
  // (share/grasptune/hand) of the library or Python module holding this code,
  // or the source tree. Throws Error if none exists.
  static std::filesystem::path DefaultPath();
  static HandModel LoadDefault() { return Load(DefaultPath()); }

  const std::filesystem::path& path() const { return path_; }
  const TriangleMesh& bind_mesh() const { return bind_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  int JointIndex(const std::string& name) const;  // -1 if absent
  int parent(int joint) const { return parents_[joint]; }

  // Global (armature-space) joint transforms for the given angles.
  std::vector<Eigen::Affine3f> JointTransforms(const JointAngles& angles) const;
  // Skinned mesh (positions and normals) for the given angles.
  TriangleMesh Pose(const JointAngles& angles) const;
  void PoseInto(const JointAngles& angles, TriangleMesh& out) const;  // reuses buffers
  // Skinned positions of only the listed vertices (3 x ids.size()); the fast
  // path for contact searches that touch one digit at a time.
  void PoseVertices(const JointAngles& angles, const std::vector<int>& ids,
                    Eigen::Matrix3Xf& out) const;

  // Vertices that belong mostly to a digit's last segment (the pad/tip region),
  // used for contact tests and fingertip positions.
  const std::vector<int>& DigitTipVertices(Digit d) const { return tip_vertices_[int(d)]; }
  // Vertices skinned mostly to any segment of the digit (for collision).
  const std::vector<int>& DigitVertices(Digit d) const { return digit_vertices_[int(d)]; }
  // Every vertex with any skin weight on a joint the digit's angles drive, so
  // everything that moves when the digit closes (collision searches).
  const std::vector<int>& DigitMovingVertices(Digit d) const { return moving_vertices_[int(d)]; }
  // Vertices that move with no digit angle (palm and back of the hand).
  const std::vector<int>& PalmVertices() const { return palm_vertices_; }
  // One vertex at the centre of the digit's pad (palmar side of the last
  // segment); grip aperture is measured between the thumb and index pads.
  int PadVertex(Digit d) const { return pad_vertex_[int(d)]; }
  // Palm centre, palm normal (unit, pointing out of the palm) and finger
  // direction (wrist to middle knuckle, unit), in the rest pose.
  Eigen::Vector3f palm_center() const { return palm_center_; }
  Eigen::Vector3f palm_normal() const { return palm_normal_; }
  Eigen::Vector3f finger_axis() const { return finger_axis_; }

 private:
  std::filesystem::path path_;
  TriangleMesh bind_;
  std::vector<std::string> joint_names_;
  std::vector<int> parents_;
  std::vector<Eigen::Affine3f> rest_global_, rest_local_, inverse_bind_;
  Eigen::Matrix<int, 4, Eigen::Dynamic> skin_joints_;
  Eigen::Matrix<float, 4, Eigen::Dynamic> skin_weights_;
  std::vector<int> tip_vertices_[kNumDigits], digit_vertices_[kNumDigits];
  std::vector<int> moving_vertices_[kNumDigits], palm_vertices_;
  Eigen::Vector3f palm_center_, palm_normal_, finger_axis_;
  // How the glove angles drive one joint: R = Ry(abd_sign * a[abd]) *
  // Rx(-flex_scale * a[flex]) * Rz(roll_per_abd * a[abd]); -1 = unused.
  struct JointDrive {
    int flex = -1, abd = -1;
    double flex_scale = 1, abd_sign = 1, roll_per_abd = 0;
  };
  std::vector<JointDrive> drive_;
  std::vector<int> fk_order_;  // parents before children
  int pad_vertex_[kNumDigits] = {0, 0, 0, 0, 0};
  // Skinning matrices G_j * inverse_bind_j, one per joint (4x4 so that the
  // per-vertex blend is whole SIMD registers).
  void SkinMatrices(const JointAngles& angles, std::vector<Eigen::Matrix4f>& out) const;
  void FinishLoad();  // derived data: hierarchy, drives, regions, palm frame
};

}  // namespace grasptune
