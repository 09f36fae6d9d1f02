#pragma once
// Reach-to-grasp actions: from a relaxed posture the hand opens to a maximum
// aperture at 60-75% of the movement, then closes onto the object along
// minimum-jerk profiles, ending in a posture found by closing each digit until
// its skin touches the object.
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "grasp/grasp_class.h"
#include "grasp/synergy.h"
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

// Trial-to-trial scatter of one person repeating one grasp of one object
// (GraspProtocol::kPaper). Every figure is a standard deviation of a Gaussian
// draw per action; README.md ("The data engine") gives the source of each.
struct TrialScatter {
  double placement_mm = 5;       // object centre relative to the hand, per hand axis
  double peak_aperture_mm = 4;   // peak grip aperture
  double peak_time = 0.04;       // time of peak aperture, fraction of movement time
  double start_flex_deg = 4;     // starting (resting) posture, per flexion angle
  double final_contact_deg = 3;  // planned final posture, per angle of a contact digit
  double final_other_deg = 5;    // final posture of the other digits, per angle
  // ScatterModel::kSynergy: the part of each posture's SD independent per
  // angle (the rest lies along the synergies of synergy.h).
  double residual_deg = 1;
  bool IsValid(std::string* error) const;
};

struct ActionOptions {
  int frames = 60;
  double sensor_noise_deg = 1.0;  // Gaussian noise added to every recorded angle
  // kVaried: the original draws (object size and placement per action).
  // kPaper: the class's one object and `scatter`; the grasp class passed to
  // GenerateAction must then come from GraspClasses(kPaper).
  GraspProtocol protocol = GraspProtocol::kVaried;
  TrialScatter scatter;
  // How the start and final postures scatter from action to action (both
  // protocols): along postural synergies, or independently per angle.
  ScatterModel scatter_model = ScatterModel::kSynergy;
  bool IsValid(std::string* error) const;
};

struct GraspAction {
  std::vector<JointAngles> frames;  // recorded angles (noise included), degrees
  JointAngles final_posture;        // contact posture without noise
  GraspObject object;
  double peak_aperture_fraction = 0;  // time of peak aperture / movement time
  double planned_peak_aperture_mm = 0;   // the aperture the hand opens to
  double planned_peak_fraction = 0;      // when it plans to (before digit jitter)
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
// Paper protocol: the class's object at its nominal place (no scatter).
GraspObject NominalObject(const HandModel& hand, const GraspClass& grasp);
// The hand frame the placement scatter is drawn in: palm normal (out of the
// palm), finger axis, across the palm towards the thumb (unit, rest pose).
void HandAxes(const HandModel& hand, Eigen::Vector3d& normal, Eigen::Vector3d& fingers, Eigen::Vector3d& across);
// Paper protocol: the nominal object displaced by `scatter.placement_mm` per
// hand axis; a ball held against the palm is then slid along the palm normal
// until it rests on the palm (its normal offset is set by that contact).
GraspObject PlaceObjectPaper(const HandModel& hand, const GraspClass& grasp, const TrialScatter& scatter,
                             std::mt19937_64& rng);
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

// The palm's skin: vertices skinned mostly to the wrist or a finger
// metacarpal (the palm proper up to the finger creases; the thenar
// eminence belongs to the thumb, as its metacarpal carries it).
std::vector<int> PalmSkinVertices(const HandModel& hand);
// Closest palm skin to the object surface, millimetres (negative inside).
double PalmGapMm(const HandModel& hand, const JointAngles& angles, const GraspObject& object);

// Thumb-pad to index-pad distance (skin vertices), millimetres.
double GripApertureMm(const HandModel& hand, const JointAngles& angles);

}  // namespace grasptune
