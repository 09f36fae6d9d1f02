#pragma once
// What `grasptune reproduce` writes besides results.json and the predictions
// files: per data set a contact sheet, per (data set, experiment) a sheet of
// sample frames of the action-tuned bank (input | estimated pose | E_NORM)
// like the paper's Table 4, and report.md with the tables of mean +- sd over
// repeats of every method beside the paper's figures.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/dataset.h"
#include "experiments/experiment.h"
#include "experiments/protocol.h"

namespace grasptune {

struct ReproduceDataset {
  std::string name, file, note;
  nlohmann::json options;  // the generator options
  std::string options_json;  // the same as text (GenerateOptions::ToJson)
  std::string hand_sha256;   // of the hand mesh file it was generated with
  std::string cache_key;     // options_json and hand_sha256: the key of the file and its runs in the cache
  std::vector<double> views;
  std::vector<std::string> classes;
  std::vector<ExperimentSpec> experiments;  // the experiments run on it
  Dataset data;
  // Companions of the same actions from other views (empty unless an
  // experiment needs them): jittered views, and one random view per action.
  Dataset jittered, any_view;
  std::string jittered_file, any_view_file;
};

struct ReproduceRun {
  MethodRun run;  // predictions kept only where the report draws them
  std::string predictions_file;  // relative to the output folder
};

// One (experiment, data set, method, preset) and its repeats.
struct ReproduceEntry {
  ExperimentSpec spec;
  std::string dataset;
  MethodSpec method;
  std::vector<ReproduceRun> runs;
};

struct ReportContext {
  std::filesystem::path out;  // output folder
  std::string hand_path;      // empty: HandModel::DefaultPath()
  double seconds = 0;
  uint64_t seed = 1;
  bool quick = false;
  int repeats = 1;
  std::string features = "pca";
  int components = 0;  // 0: each preset's
};
// "30", or for 0 what each preset takes.
std::string ComponentsText(int components);

// Plain-text tables of one (data set, experiment): RMS and E_SEL, mean +- sd
// over repeats per method, the paper's figures in the last row.
std::string FormatSummaryTable(const std::vector<ReproduceEntry>& entries, const std::string& dataset,
                               const std::string& experiment);

// Writes <dataset>/preview.png, <dataset>/<experiment>/samples.png and
// report.md. Returns the paths written, relative to ctx.out.
std::vector<std::string> WriteReport(const ReportContext& ctx, const std::vector<ReproduceDataset>& datasets,
                                     const std::vector<ReproduceEntry>& entries);

}  // namespace grasptune
