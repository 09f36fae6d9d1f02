#pragma once
// Grasp classes are data: one entry per class in data/grasp_classes.json,
// built into the library (grasp_table_json.h), or in a user's JSON file
// (--grasp-table; grasp_table.h merges it). A new class is a new entry, not
// new code.
#include <string>
#include <vector>

#include "hand/hand_model.h"

namespace grasptune {

enum class ObjectShape { kSphere, kCylinder };
const char* ObjectShapeToString(ObjectShape s);

// Which table of classes a data set draws from (see dataset_presets.h):
//   kVaried  object size and placement drawn per action (the original generator)
//   kPaper   the paper's protocol: one object per class, the same grasp repeated
//            with a person's trial-to-trial scatter (TrialScatter in action.h)
enum class GraspProtocol { kVaried, kPaper };
const char* GraspProtocolToString(GraspProtocol p);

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
  // Proximal-first wrap of the fingers (paper WH): each finger closes MCP
  // and abduction first, its PIP moving at half their rate, until it
  // touches; then the PIP alone until the finger touches again, so the
  // proximal and middle phalanges lie on the object. The thumb closes along
  // its straight path.
  bool proximal_first = false;
  // Paper protocol: where the one object sits, as the offset of its centre
  // from the rest palm centre along (palm normal, finger axis, across the
  // palm towards the thumb), millimetres; cylinders lie along the across
  // axis turned by object_axis_deg[0] about the palm normal, then by
  // object_axis_deg[1] about the finger axis. kPalm: the centre then slides
  // out along the palm normal until the object rests on the palm.
  double object_offset_mm[3] = {0, 0, 0};
  double object_axis_deg[2] = {0, 0};
  // Per-action variability: SD of Gaussian perturbations of `open`, and of
  // the flexion shared by all non-contact digits (one factor, as MCP and PIP
  // flexion of neighbouring fingers are strongly correlated in people), plus
  // independent per-angle scatter.
  double open_sd_deg = 5;
  double curl_sd_deg = 8;
  double rest_sd_deg = 3;
  bool MakesContact(Digit d) const;
};

// The built-in table (data/grasp_classes.json, "varied"). The first two are
// the paper's PG and WH. A user's table is a GraspTable (grasp_table.h).
const std::vector<GraspClass>& GraspClasses();
// Throws Error listing the known classes when `name` is unknown.
const GraspClass& FindGraspClass(const std::string& name);
int GraspClassIndex(const std::string& name);  // index in GraspClasses(), throws like Find
// The table of a protocol: kVaried is GraspClasses(); kPaper holds the
// paper's two classes only, one object each (min size == max size): PG a pen
// cup pinched by the thumb, index and middle pads, WH a tennis ball wrapped
// against the palm. FindGraspClass throws Error naming the protocol's
// classes when `name` is not among them.
const std::vector<GraspClass>& GraspClasses(GraspProtocol protocol);
const GraspClass& FindGraspClass(const std::string& name, GraspProtocol protocol);

}  // namespace grasptune
