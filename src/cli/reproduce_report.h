#pragma once
// The files `grasptune reproduce` writes into its output folder besides
// results.json: per experiment predictions.csv, charts of RMS and E_SEL by
// viewpoint, a sheet of sample frames (input | estimated pose | E_NORM) like
// the paper's Table 4, and report.md tying them together.
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "experiments/experiment.h"

namespace grasptune {

struct ReportContext {
  std::filesystem::path out;  // output folder
  const Dataset* data = nullptr;
  std::string hand_path;      // empty: HandModel::DefaultPath()
  double seconds = 0;
  uint64_t seed = 1;
  bool quick = false;
  std::string dataset_note;   // one line on where the data came from
};

// Writes <name>/predictions.csv, <name>/rms.png, <name>/esel.png (where E_SEL
// applies), <name>/samples.png for every experiment, then report.md.
// Returns the paths written, relative to ctx.out.
std::vector<std::string> WriteReport(const ReportContext& ctx, const std::vector<ExperimentResult>& results);

}  // namespace grasptune
