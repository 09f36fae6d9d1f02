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
  GenerateOptions o;
  if (name == "varied") return o;
  if (name == "paper") return o;  // interim: the paper protocol's options replace this (issue 7)
  Fail("unknown data set '{}' (known: {})", name, fmt::join(DatasetPresetNames(), ", "));
}

}  // namespace grasptune
