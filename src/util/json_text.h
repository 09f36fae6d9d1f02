#pragma once
// JSON text in and out through one compiled copy of nlohmann-json's parser
// and serializer (json_text.cpp). Calling json::parse or json::dump directly
// instantiates the parser, its lexer and the serializer in the calling unit:
// about 3 s of compiling per unit at the libraries' optimisation, 1.5 s in
// the glue code. Both behave exactly as nlohmann-json's own.
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace grasptune {

// nlohmann::json::parse(text): throws nlohmann::json::parse_error (with the
// byte position) on text that is not JSON.
nlohmann::json ParseJson(std::string_view text);

// j.dump(indent): one line when indent < 0, else that many spaces per level.
// Throws nlohmann::json::type_error on a string that is not UTF-8.
std::string DumpJson(const nlohmann::json& j, int indent = -1);

}  // namespace grasptune
