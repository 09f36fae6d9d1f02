#pragma once
// A skinned hand loaded from any glTF 2.0 file whose joints use the WebXR hand
// joint names. The hierarchy is rebuilt from the names (the default file stores
// none). Posing: forward kinematics from the 16 glove angles, then linear blend
// skinning with up to 4 influences per vertex.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "hand/angles.h"
#include "hand/mesh.h"

namespace grasptune {

enum class Digit : int { kThumb = 0, kIndex, kMiddle, kRing, kPinky };
inline constexpr int kNumDigits = 5;

class HandModel {
 public:
  // Throws Error naming the file: missing, not glTF, no skin, joints missing.
  static HandModel Load(const std::filesystem::path& path);
  // $GRASPTUNE_HAND if set, else data/hand/right.glb beside the executable's
  // parent directory or the source tree. Throws Error if none exists.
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

  // Vertices that belong mostly to a digit's last segment (the pad/tip region),
  // used for contact tests and fingertip positions.
  const std::vector<int>& DigitTipVertices(Digit d) const { return tip_vertices_[int(d)]; }
  // Vertices skinned mostly to any segment of the digit (for collision).
  const std::vector<int>& DigitVertices(Digit d) const { return digit_vertices_[int(d)]; }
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
  Eigen::Vector3f palm_center_, palm_normal_, finger_axis_;
  // Joint index used by each glove angle's rotation (filled at load).
  std::vector<int> angle_joint_;
};

}  // namespace grasptune
