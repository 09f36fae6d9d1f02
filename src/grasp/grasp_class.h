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
};

// The built-in table. The first two are the paper's PG and WH.
const std::vector<GraspClass>& GraspClasses();
// Throws Error listing the known classes when `name` is unknown.
const GraspClass& FindGraspClass(const std::string& name);
int GraspClassIndex(const std::string& name);  // index in GraspClasses(), throws like Find

}  // namespace grasptune
