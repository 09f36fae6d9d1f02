#pragma once
// Reach-to-grasp actions: from a relaxed posture the hand opens to a maximum
// aperture at 60-75% of the movement, then closes onto the object along
// minimum-jerk profiles, ending in a posture found by closing each digit until
// its skin touches the object.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "grasp/grasp_class.h"
#include "hand/hand_model.h"

namespace grasptune {

struct GraspObject {
  ObjectShape shape = ObjectShape::kSphere;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // metres, armature frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   // cylinder axis (unit)
  double radius = 0.03;                              // metres
  double half_length = 0.05;                         // cylinders
  // Signed distance from p to the surface (negative inside).
  double SignedDistance(const Eigen::Vector3d& p) const;
  TriangleMesh Tessellate(int segments = 32) const;  // for rendering
};

struct ActionOptions {
  int frames = 60;
  double sensor_noise_deg = 1.0;  // Gaussian noise added to every recorded angle
  bool IsValid(std::string* error) const;
};

struct GraspAction {
  std::vector<JointAngles> frames;  // recorded angles (noise included), degrees
  JointAngles final_posture;        // contact posture without noise
  GraspObject object;
  double peak_aperture_fraction = 0;  // time of peak aperture / movement time
};

// One action of `grasp`. All randomness comes from `rng`.
GraspAction GenerateAction(const HandModel& hand, const GraspClass& grasp,
                           const ActionOptions& options, std::mt19937_64& rng);

// Final posture for `object`: closes each digit along its coupled closing path
// until its skin touches the object (no penetration deeper than 1 mm).
// Closing paths run from `preshape` to grasp.closed.
JointAngles CloseOnObject(const HandModel& hand, const GraspClass& grasp, const GraspObject& object,
                          const JointAngles& preshape);
// Same with explicit path ends (per-action resting flexion of non-contact
// digits, for instance).
JointAngles CloseOnObject(const HandModel& hand, const GraspClass& grasp, const GraspObject& object,
                          const JointAngles& preshape, const JointAngles& target);

// Where the object of `grasp` sits for a hand whose preshape is `open`
// (nominal placement of the class, varied by a few mm and degrees from rng).
GraspObject PlaceObject(const HandModel& hand, const GraspClass& grasp, const JointAngles& open,
                        double diameter_m, std::mt19937_64& rng);
// `a` with the thumb at its lower limits, extended into the palm plane: the
// posture objects are placed against, and where a thumb that starts inside
// the object escapes to.
JointAngles ThumbTucked(const JointAngles& a);

struct ContactReport {
  double max_penetration_mm = 0;             // deepest skin vertex inside the object
  double gap_mm[kNumDigits] = {0, 0, 0, 0, 0};  // closest skin of each digit to the surface
};
ContactReport MeasureContact(const HandModel& hand, const JointAngles& angles,
                             const GraspObject& object);

// Thumb-pad to index-pad distance (skin vertices), millimetres.
double GripApertureMm(const HandModel& hand, const JointAngles& angles);

}  // namespace grasptune
