#pragma once
// Grasp classes are data: one table entry per class (see grasp_class.cpp). A
// new class is a new entry, not new code.
#include <string>
#include <vector>

#include "hand/hand_model.h"

namespace grasptune {

enum class ObjectShape { kSphere, kCylinder };
const char* ObjectShapeToString(ObjectShape s);

// How the object sits relative to the hand (armature frame of the rest hand).
enum class Placement {
  kPalm,       // centred on the palm normal at knuckle level (power grasps)
  kPads,       // between the thumb pad and the index (and middle) pads
  kIndexSide,  // against the radial side of the index middle phalanx (lateral pinch)
};

struct GraspClass {
  std::string name;         // short code used on the command line: "PG", "WH", ...
  std::string description;  // one line for --help and reports
  ObjectShape shape = ObjectShape::kSphere;
  double min_size_mm = 0, max_size_mm = 0;  // sphere/cylinder diameter
  double cylinder_length_mm = 0;            // for cylinders
  std::vector<Digit> contact_digits;        // digits that must touch the object
  Placement placement = Placement::kPalm;
  // The closing path of every digit runs in a straight line in angle space
  // from `open` (the widest preshape) to `closed`; contact digits stop where
  // their skin first touches the object, the others at `closed`, their
  // resting flexion, unless they touch the object first.
  JointAngles open = JointAngles::Zero();
  JointAngles closed = JointAngles::Zero();
  // Power grasps: after the first touch the distal joints (PIP, thumb IP)
  // keep flexing until they touch too, so the digit wraps the object.
  bool wrap = false;
  // Per-action variability: SD of Gaussian perturbations of `open`, and of
  // the flexion shared by all non-contact digits (one factor, as MCP and PIP
  // flexion of neighbouring fingers are strongly correlated in people), plus
  // independent per-angle scatter.
  double open_sd_deg = 5;
  double curl_sd_deg = 8;
  double rest_sd_deg = 3;
  bool MakesContact(Digit d) const;
};

// The built-in table. The first two are the paper's PG and WH.
const std::vector<GraspClass>& GraspClasses();
// Throws Error listing the known classes when `name` is unknown.
const GraspClass& FindGraspClass(const std::string& name);
int GraspClassIndex(const std::string& name);  // index in GraspClasses(), throws like Find

}  // namespace grasptune
