// The built-in grasp classes are data/grasp_classes.json (grasp_table_json.h);
// this file keeps the name-based look-ups of grasp_class.h over that table.
#include "grasp/grasp_class.h"

#include <algorithm>

#include "grasp/grasp_table_json.h"
#include "util/error.h"

namespace grasptune {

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

const std::vector<GraspClass>& GraspClasses() { return BuiltinGraspTable().varied; }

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
  return BuiltinGraspTable().Classes(protocol);
}

const GraspClass& FindGraspClass(const std::string& name, GraspProtocol protocol) {
  return BuiltinGraspTable().Get(name, protocol);
}

}  // namespace grasptune
