#pragma once
// What `grasptune reproduce` and `grasptune eval` write: comparison tables
// (ours beside the paper's), results JSON, and per-frame predictions CSV:
//   action,frame,class,view,selected_class,selected_view,true_<angle> x16,est_<angle> x16
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/metrics.h"

namespace grasptune {

// Plain-text table, one row per (class, view): frames, RMS ours | paper,
// E_NORM mean +- std ours | paper, E_SEL ours | paper ("-" where absent).
std::string FormatComparisonTable(const std::string& experiment, const std::vector<GroupMetrics>& rows);
// The same as a Markdown table.
std::string FormatComparisonMarkdown(const std::string& experiment, const std::vector<GroupMetrics>& rows);

// {"class","view","frames","rms","enorm_mean","enorm_std","esel_pct"(null),
//  "joint_rmse":{name: deg}, "paper":{...} or null}
nlohmann::json GroupToJson(const std::string& experiment, const GroupMetrics& g);
nlohmann::json ConfusionToJson(const ConfusionMatrix& c);

struct Evaluation;
// What `grasptune eval --json` writes and Python's evaluate returns:
// {"version","kernel","model","data","rows":[GroupToJson(experiment, g)...],
//  "confusion","soft_temperature" (null when <= 0)}. `experiment` ("" or a
// paper experiment's name) picks the paper's figures put beside each row.
nlohmann::json EvaluationToJson(const Evaluation& ev, const std::string& model, const std::string& data,
                                const std::string& experiment, double soft_temperature);

void WritePredictionsCsv(const std::filesystem::path& path, const std::vector<Prediction>& predictions);
// Throws Error naming the file and line when malformed.
std::vector<Prediction> ReadPredictionsCsv(const std::filesystem::path& path);

}  // namespace grasptune
