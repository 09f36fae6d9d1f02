#pragma once
// A table of grasp classes for each protocol, looked up by name. The built-in
// table is data/grasp_classes.json, compiled into the library
// (grasp_table_json.h); a user's JSON file adds classes to it or replaces
// classes of the same name (MergeGraspTables).
#include <string>
#include <vector>

#include "grasp/grasp_class.h"

namespace grasptune {

struct GraspTable {
  std::vector<GraspClass> varied, paper;

  std::vector<GraspClass>& Classes(GraspProtocol protocol) {
    return protocol == GraspProtocol::kPaper ? paper : varied;
  }
  const std::vector<GraspClass>& Classes(GraspProtocol protocol) const {
    return protocol == GraspProtocol::kPaper ? paper : varied;
  }
  // Null when `protocol` has no class `name`.
  const GraspClass* Find(const std::string& name, GraspProtocol protocol) const;
  // Throws Error naming the protocol's classes when `name` is not among them.
  const GraspClass& Get(const std::string& name, GraspProtocol protocol) const;
  std::string KnownNames(GraspProtocol protocol) const;  // "PG, WH, ..."
};

// `base` with every class of `user`: one of the same name (and protocol)
// replaces the base's in place, the others follow in the user's order.
GraspTable MergeGraspTables(const GraspTable& base, const GraspTable& user);

}  // namespace grasptune
