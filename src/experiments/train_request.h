#pragma once
// The options of a training run as `grasptune train`, Python's
// grasptune.train and the C++ API's TrainSettings give them, mapped to a
// BankSpec in one place: a preset, then each override the caller set.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/bank_builder.h"
#include "grasptune/train_settings.h"

namespace grasptune {

// The fields are the public api::TrainSettings (include/grasptune/
// train_settings.h), declared once.
using TrainRequest = api::TrainSettings;

// How a caller names its options in messages: "--mdn-select" on the command
// line, "mdn_select" in Python (the default).
using OptionNamer = std::function<std::string(std::string_view field)>;
std::string CommandLineOptionName(std::string_view field);

// The checked spec; throws Error naming the option at fault.
BankSpec ToBankSpec(const TrainRequest& request, const OptionNamer& name = nullptr);

}  // namespace grasptune
