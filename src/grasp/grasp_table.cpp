#include "grasp/grasp_table.h"

#include "util/error.h"

namespace grasptune {

const GraspClass* GraspTable::Find(const std::string& name, GraspProtocol protocol) const {
  for (const GraspClass& g : Classes(protocol))
    if (g.name == name) return &g;
  return nullptr;
}

const GraspClass& GraspTable::Get(const std::string& name, GraspProtocol protocol) const {
  if (const GraspClass* g = Find(name, protocol)) return *g;
  Fail("unknown grasp class '{}' for the {} data set (known: {})", name, GraspProtocolToString(protocol),
       KnownNames(protocol));
}

std::string GraspTable::KnownNames(GraspProtocol protocol) const {
  std::string known;
  for (const GraspClass& g : Classes(protocol)) known += (known.empty() ? "" : ", ") + g.name;
  return known;
}

GraspTable MergeGraspTables(const GraspTable& base, const GraspTable& user) {
  GraspTable out = base;
  for (GraspProtocol p : {GraspProtocol::kVaried, GraspProtocol::kPaper}) {
    std::vector<GraspClass>& mine = out.Classes(p);
    for (const GraspClass& g : user.Classes(p)) {
      bool replaced = false;
      for (GraspClass& old : mine)
        if (old.name == g.name) old = g, replaced = true;
      if (!replaced) mine.push_back(g);
    }
  }
  return out;
}

}  // namespace grasptune
