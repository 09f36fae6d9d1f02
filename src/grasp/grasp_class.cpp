// The table of grasp classes. Postures are in the 16 glove angles (degrees),
// order: thumb cmc_flex, cmc_abd, mcp, ip; then mcp, pip, abd of index,
// middle, ring, pinky.
#include "grasp/grasp_class.h"

#include <algorithm>

#include "util/error.h"

namespace grasptune {
namespace {

JointAngles Posture(std::initializer_list<double> v) {
  GT_CHECK(v.size() == kNumAngles);
  JointAngles a;
  int i = 0;
  for (double x : v) a[i++] = x;
  return a;
}

std::vector<GraspClass> BuildTable() {
  std::vector<GraspClass> t;
  const std::vector<Digit> all = {Digit::kThumb, Digit::kIndex, Digit::kMiddle, Digit::kRing, Digit::kPinky};

  // PG: the paper's precision grip. The closing paths run through the
  // measured thumb-index pad pinch of ../notes/hand-model.md (thumb 34, 23.5,
  // 0, 0; index 59, 42, -5) at s = 1/1.4; the object sits where the pads meet.
  GraspClass pg;
  pg.name = "PG";
  pg.description = "precision grip: thumb and index pads on a small cylinder (pen, pen-cup rim), 8-30 mm";
  pg.shape = ObjectShape::kCylinder;
  pg.min_size_mm = 8;
  pg.max_size_mm = 30;
  pg.cylinder_length_mm = 60;
  pg.contact_digits = {Digit::kThumb, Digit::kIndex};
  pg.placement = Placement::kPads;
  pg.open = Posture({-5, 35, -5, -5, 10, 5, -3, 10, 10, 0, 15, 15, 0, 20, 20, 5});
  pg.closed = Posture({49.6, 18.3, 2, 2, 78.6, 56.8, -5.8, 30, 45, 0, 40, 55, 0, 50, 60, 0});
  t.push_back(pg);

  // WH: the paper's whole-hand grasp of a ball resting on the palm; closing
  // from a spread hand, all five digits wrap it.
  GraspClass wh;
  wh.name = "WH";
  wh.description = "whole-hand power grasp of a ball held against the palm, 55-80 mm";
  wh.shape = ObjectShape::kSphere;
  wh.min_size_mm = 55;
  wh.max_size_mm = 80;
  wh.contact_digits = all;
  wh.placement = Placement::kPalm;
  wh.open = Posture({-10, 35, 0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 5, 0, 0, 12});
  wh.closed = Posture({40, 30, 40, 80, 90, 110, 3, 90, 110, 0, 90, 110, 3, 90, 110, 8});
  wh.wrap = true;
  t.push_back(wh);

  // LP (Feix: lateral pinch): thumb pad presses a thin object against the
  // radial side of the index middle phalanx; the other fingers curl.
  GraspClass lp;
  lp.name = "LP";
  lp.description = "lateral pinch: thumb pad on a thin bar against the side of the index, 4-10 mm";
  lp.shape = ObjectShape::kCylinder;
  lp.min_size_mm = 4;
  lp.max_size_mm = 10;
  lp.cylinder_length_mm = 50;
  lp.contact_digits = {Digit::kThumb, Digit::kIndex};
  lp.placement = Placement::kIndexSide;
  lp.open = Posture({-10, 10, 0, 0, 55, 75, 0, 40, 50, 0, 45, 55, 0, 50, 60, 5});
  lp.closed = Posture({50, -10, 20, 20, 55, 75, 0, 70, 90, 0, 75, 90, 0, 80, 90, 0});
  t.push_back(lp);

  // MW (Feix: medium wrap): a cylinder lying obliquely across the palm,
  // fingers and thumb wrapped around it.
  GraspClass mw;
  mw.name = "MW";
  mw.description = "medium wrap: power grasp of a cylinder across the palm, 25-45 mm";
  mw.shape = ObjectShape::kCylinder;
  mw.min_size_mm = 25;
  mw.max_size_mm = 45;
  mw.cylinder_length_mm = 140;
  mw.contact_digits = all;
  mw.placement = Placement::kPalm;
  mw.open = Posture({-10, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  mw.closed = Posture({50, 35, 50, 80, 90, 110, 0, 90, 110, 0, 90, 110, 0, 90, 110, 0});
  mw.wrap = true;
  t.push_back(mw);
  return t;
}

// The paper's protocol (one object per class, the same grasp repeated):
// PG pinches the wall of one pen cup between the thumb pad and the index and
// middle pads, palm clear; WH holds one tennis ball against the palm, the
// fingers wrapped round it from the base (GraspClass::proximal_first). Postures and the
// object offsets were found by a search on the default hand (see README,
// "The data engine"); tests/grasp check the contacts they give.
std::vector<GraspClass> BuildPaperTable() {
  const std::vector<Digit> all = {Digit::kThumb, Digit::kIndex, Digit::kMiddle, Digit::kRing, Digit::kPinky};
  std::vector<GraspClass> t;
  GraspClass pg;
  pg.name = "PG";
  pg.description = "precision grip of one pen cup (80 mm cylinder): thumb pad against index and middle pads";
  pg.shape = ObjectShape::kCylinder;
  pg.min_size_mm = pg.max_size_mm = 80;
  pg.cylinder_length_mm = 100;
  pg.contact_digits = {Digit::kThumb, Digit::kIndex, Digit::kMiddle};
  pg.placement = Placement::kPads;
  // The pinch found by the search: thumb 9.1, 27.8, 2.2, -5.0; index 25.6,
  // 15.1, 4.0; middle 34.3, 16.9, 7.7 (pads within 1.2 mm of the wall, 76 mm
  // apart, palm skin 21 mm clear; the ring resting at 55/65 touches the cup
  // too). The closing paths pass through it at s = 1 / 1.4 from the open
  // hand, whose thumb lies low and wide of the cup.
  pg.open = Posture({-10, 18, -10, -10, -5, 0, 4.0, -5, 0, 7.7, 15, 15, 0, 20, 20, 5});
  pg.closed = Posture({16.7, 31.7, 7.1, -3.0, 37.8, 21.1, 4.0, 50.0, 23.7, 7.7, 55, 65, 0, 60, 65, 0});
  pg.object_offset_mm[0] = 79.5;
  pg.object_offset_mm[1] = 64.5;
  pg.object_offset_mm[2] = 36.2;
  pg.object_axis_deg[0] = 30.4;
  pg.object_axis_deg[1] = -2.6;
  t.push_back(pg);

  GraspClass wh;
  wh.name = "WH";
  wh.description = "whole-hand grasp of one tennis ball (67 mm) wrapped against the palm";
  wh.shape = ObjectShape::kSphere;
  wh.min_size_mm = wh.max_size_mm = 67;
  wh.contact_digits = all;
  wh.placement = Placement::kPalm;
  wh.open = Posture({-15, 10, 0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 5, 0, 0, 12});
  wh.closed = Posture({45, 45, 50, 80, 90, 110, 3, 90, 110, 0, 90, 110, 3, 90, 110, 8});
  wh.proximal_first = true;
  // Centre at the knuckle line (27.4 mm distal of the palm centre): the
  // proximal phalanges then reach the ball before the fingertips do.
  wh.object_offset_mm[1] = 27;
  t.push_back(wh);
  return t;
}

int IndexIn(const std::vector<GraspClass>& t, const std::string& name, GraspProtocol protocol) {
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].name == name) return int(i);
  std::string known;
  for (const GraspClass& g : t) known += (known.empty() ? "" : ", ") + g.name;
  Fail("unknown grasp class '{}' for the {} data set (known: {})", name, GraspProtocolToString(protocol), known);
}

}  // namespace

const char* GraspProtocolToString(GraspProtocol p) {
  switch (p) {
    case GraspProtocol::kVaried: return "varied";
    case GraspProtocol::kPaper: return "paper";
  }
  return "?";
}

const char* ObjectShapeToString(ObjectShape s) {
  switch (s) {
    case ObjectShape::kSphere: return "sphere";
    case ObjectShape::kCylinder: return "cylinder";
  }
  return "?";
}

bool GraspClass::MakesContact(Digit d) const {
  return std::find(contact_digits.begin(), contact_digits.end(), d) != contact_digits.end();
}

const std::vector<GraspClass>& GraspClasses() {
  static const std::vector<GraspClass> table = BuildTable();
  return table;
}

int GraspClassIndex(const std::string& name) {
  const std::vector<GraspClass>& t = GraspClasses();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].name == name) return int(i);
  std::string known;
  for (const GraspClass& g : t) known += (known.empty() ? "" : ", ") + g.name;
  Fail("unknown grasp class '{}' (known: {})", name, known);
}

const GraspClass& FindGraspClass(const std::string& name) { return GraspClasses()[GraspClassIndex(name)]; }

const std::vector<GraspClass>& GraspClasses(GraspProtocol protocol) {
  if (protocol == GraspProtocol::kVaried) return GraspClasses();
  static const std::vector<GraspClass> paper = BuildPaperTable();
  return paper;
}

const GraspClass& FindGraspClass(const std::string& name, GraspProtocol protocol) {
  const std::vector<GraspClass>& t = GraspClasses(protocol);
  return t[IndexIn(t, name, protocol)];
}

}  // namespace grasptune
