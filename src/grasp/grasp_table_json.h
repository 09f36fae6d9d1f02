#pragma once
// Grasp tables as JSON (README, "Grasp tables", describes every field):
//   {"format": 1, "notes": "...", "varied": [class, ...], "paper": [class, ...]}
// The built-in table is data/grasp_classes.json, embedded in the library at
// build time and parsed on first use; a user's file has the same form (either
// list may be left out) and is checked field by field: every error names the
// file, the class and the field.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/grasp_table.h"

namespace grasptune {

// Parses the text of a grasp table; `source` names it in error messages (the
// file's path). Throws Error on anything malformed.
GraspTable ParseGraspTable(const std::string& text, const std::string& source);
// Reads and parses the file at `path` (Error when it is missing or malformed).
GraspTable ReadGraspTableFile(const std::filesystem::path& path);
// The built-in table (data/grasp_classes.json), parsed once, thread-safely.
const GraspTable& BuiltinGraspTable();
// The built-in table merged with the file at `path` (MergeGraspTables).
GraspTable LoadGraspTable(const std::filesystem::path& path);

// Every field of `g`, in the form a table file takes (what data sets store).
nlohmann::json GraspClassToJson(const GraspClass& g);

}  // namespace grasptune
