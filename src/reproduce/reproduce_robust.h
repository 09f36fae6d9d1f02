#pragma once
// ROBUST in `grasptune reproduce`: the runs' metrics on perturbed test frames
// (experiments/perturbation.h) summarised over repeats, as results.json's
// "robust" section and a section of report.md with a picture.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reproduce/reproduce_report.h"

namespace grasptune {

// Whether reproduce runs ROBUST on this (data set, experiment): DA-TEST and
// DV-TEST-1 of the data set `paper`.
bool RobustApplies(const std::string& dataset, const std::string& experiment);

// Per entry with perturbed runs (reproduce perturbs repeat 0 only): per
// perturbation and test set the mean over those runs of RMS and E_SEL, and
// their ratio / difference to the unperturbed means of the same runs.
nlohmann::json RobustJson(const std::vector<ReproduceEntry>& entries);

// report.md's ROBUST section (empty when no entry has perturbed runs); writes
// <dataset>/<experiment>/robust.png per (data set, experiment), adding the
// paths to `written`.
std::string RobustReport(const std::filesystem::path& out, const std::vector<ReproduceEntry>& entries,
                         std::vector<std::string>* written);

}  // namespace grasptune
