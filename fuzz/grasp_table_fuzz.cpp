// The grasp table reader behind --grasp-table and grasp_table=: any bytes
// give a table or a grasptune::Error, and a table that parses also merges
// with the built-in one.
#include "fuzz_input.h"
#include "grasp/grasp_table_json.h"
#include "util/json_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  grasptune::fuzz::ExpectOnlyErrors([&] {
    const grasptune::GraspTable t = grasptune::ParseGraspTable(text, "fuzz.json");
    grasptune::MergeGraspTables(grasptune::BuiltinGraspTable(), t);
    for (const auto& g : t.varied) grasptune::DumpJson(grasptune::GraspClassToJson(g));
  });
  return 0;
}
