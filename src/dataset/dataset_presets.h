#pragma once
// Named data sets: the generator options behind `--dataset NAME`.
//   paper   the paper's protocol: one object per class grasped 20 times
//   varied  object size and placement drawn per action (the harder benchmark)
#include <string>
#include <vector>

#include "dataset/generator.h"

namespace grasptune {

const std::vector<std::string>& DatasetPresetNames();  // {"paper", "varied"}
// Throws Error naming the known presets when `name` is not one of them.
GenerateOptions DatasetPreset(const std::string& name);

}  // namespace grasptune
