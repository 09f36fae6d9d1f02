#include "dataset/dataset_presets.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/error.h"

namespace grasptune {

const std::vector<std::string>& DatasetPresetNames() {
  static const std::vector<std::string> names{"paper", "varied"};
  return names;
}

GenerateOptions DatasetPreset(const std::string& name) {
  GenerateOptions o;  // PG, WH x 9 views x 20 actions x 60 frames, 1 degree sensor noise
  if (name == "varied") return o;
  if (name == "paper") {
    // One pen cup and one tennis ball, each grasped 20 times with the
    // trial-to-trial scatter of TrialScatter's defaults (sources: README).
    o.action.protocol = GraspProtocol::kPaper;
    o.action.scatter = TrialScatter{};
    return o;
  }
  Fail("unknown data set '{}' (known: {})", name, fmt::join(DatasetPresetNames(), ", "));
}

}  // namespace grasptune
