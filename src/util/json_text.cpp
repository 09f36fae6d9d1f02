#include "util/json_text.h"

#include <nlohmann/json.hpp>

namespace grasptune {

nlohmann::json ParseJson(std::string_view text) { return nlohmann::json::parse(text); }

std::string DumpJson(const nlohmann::json& j, int indent) { return j.dump(indent); }

}  // namespace grasptune
