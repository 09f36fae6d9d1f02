// Made bank_format1.gtm and bank_format2.gtm (kept here for
// OldModelFiles.* in tests/bank/module_bank_test.cpp) from
// fuzz/corpus/archive/tiny.gtm, a format 3 file: each is written with the
// fields, in the order, that ModuleBank::SaveToBytes wrote in its format
// (src/bank/bank_file.cpp at 37bdb6b^ for 1 and at 5a9f73a^ for 2; the
// nested networks' and the extractor's layouts have not changed since).
// Not built by CMake; it was compiled once against a build folder's
// libraries:
//   g++ -std=c++20 -march=x86-64-v3 -Isrc -Ibuild/generated -I/usr/include/eigen3 \
//     tests/bank/data/make_old_formats.cpp build/libgt_bank.a build/libgt_features.a \
//     build/libgt_nn.a build/libgt_util.a build/libgt_hand.a -lfmt -lpng -fopenmp -o /tmp/make_old
//   /tmp/make_old fuzz/corpus/archive/tiny.gtm tests/bank/data
#include <cstdio>
#include <filesystem>
#include <string>

#include "bank/module_bank.h"
#include "bank/training_json.h"
#include "features/feature_extractor.h"
#include "util/archive.h"
#include "util/json_text.h"

using namespace grasptune;

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const ModuleBank bank = ModuleBank::Load(argv[1]);
  for (int format : {1, 2}) {
    ArchiveWriter w("system");
    w.I64("bank_format", format);
    w.Str("grasptune_version", format == 1 ? "0.1.0 (format 1, rewritten)" : "0.1.0 (format 2, rewritten)");
    w.Str("info", DumpJson(bank.info()));
    SaveFeatureExtractor(bank.extractor(), w);
    w.I64("modules", int64_t(bank.modules().size()));
    for (const auto& m : bank.modules()) {
      ArchiveWriter c("module");
      c.Str("class", m.key.grasp_class);
      c.F64("azimuth_deg", m.key.azimuth_deg);
      c.F64("elevation_deg", m.key.elevation_deg);
      if (format >= 2) m.skip.Save(c, "skip");
      m.inverse.Save(c);
      m.forward.Save(c);
      c.Str("selection", DumpJson(SelectionToJson(m.selection)));
      w.Child("module", c);
    }
    w.Save(std::filesystem::path(argv[2]) / ("bank_format" + std::to_string(format) + ".gtm"));
  }
  std::puts("written");
  return 0;
}
