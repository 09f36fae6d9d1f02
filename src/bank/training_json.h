#pragma once
// Training summaries and model-selection results as JSON, for model files,
// reports and `grasptune train` output.
#include <nlohmann/json.hpp>

#include "bank/module.h"

namespace grasptune {

nlohmann::json TrainingSummaryToJson(const TrainingSummary& s);  // without the per-iteration history
TrainingSummary TrainingSummaryFromJson(const nlohmann::json& j);
nlohmann::json SelectionToJson(const ModuleSelection& s);
// Throws Error naming `source` when malformed.
ModuleSelection SelectionFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace grasptune
