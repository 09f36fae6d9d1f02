#pragma once
// What a trained bank is, for `grasptune info` and Python's Model.info: its
// modules with every grid point tried, the ones kept and how their training
// ended, the feature extractor, and what the bank records about its split and
// data set (ModuleBank::info()).
#include <string>

#include <nlohmann/json.hpp>

#include "bank/module_bank.h"

namespace grasptune {

nlohmann::json DescribeBank(const ModuleBank& bank);
// The same as text, several lines, for a terminal.
std::string DescribeBankText(const ModuleBank& bank, const std::string& source);

}  // namespace grasptune
