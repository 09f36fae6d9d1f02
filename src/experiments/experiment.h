#pragma once
// The paper's experiments: which modules a bank has and which frames it is
// tested on. Each experiment fits its own FE on its own training images and
// trains its own modules.
#include <functional>
#include <string>
#include <vector>

#include "experiments/bank_builder.h"

namespace grasptune {

struct ExperimentSpec {
  std::string name;
  std::vector<std::string> classes;
  std::vector<double> module_views;  // one module per class and view
  std::vector<double> test_views;
  bool esel_applies = true;  // false when tested on views without a module
  // Training and validation frames from the data set's jittered companion
  // (GenerateOptions::ViewPlan::kJittered): each module takes the frames
  // within view_band_deg of its view. Off: the frames at exactly its view.
  bool jittered_training = false;
  double view_band_deg = 0;
  // Test frames from the random-view companion (ViewPlan::kRandom): the test
  // actions of each class, each seen from its own azimuths, one row per class
  // (test_views is then empty). Off: the data set's frames at test_views.
  bool any_view = false;
};

// The jitter of the jittered companion data sets (degrees, uniform): under
// half of DV-TEST-2's 20-degree gap between module and test views, so that
// no module is trained on a view it is tested on.
inline constexpr double kViewJitterDeg = 9;

// The experiments beyond the paper for a set of views (sorted, spaced evenly
// enough for a DV-TEST-2): DV-TEST-2-JITTER (DV-TEST-2's modules trained on
// their jittered frames) and ANY-VIEW (DV-TEST-1's modules trained on their
// jittered frames, tested on views none of them has).
std::vector<ExperimentSpec> ViewExperiments(std::vector<double> views);

// DA-TEST (view 0, PG and WH, 2 modules); DV-TEST-1 (PG, 9 views -80..80, 9
// modules); DV-TEST-2 (PG, modules at 0, +-40, +-80, tested on +-20, +-60).
std::vector<ExperimentSpec> PaperExperiments();
// The same three experiments on any set of views (sorted): DA-TEST at the view
// nearest 0 (only when the classes include WH), DV-TEST-1 on every view,
// DV-TEST-2 with modules at every other view and tests on the others (only
// with two views or more). For the paper's nine views: PaperExperiments().
std::vector<ExperimentSpec> ExperimentsForViews(std::vector<double> views, const std::vector<std::string>& classes);

struct ExperimentOptions {
  SplitOptions split;
  uint64_t seed = 1;
  int components = 0;  // features D; 0: the preset's (train.default_components)
  BankTrainOptions train;
  EstimateOptions estimate;
};

struct ExperimentResult {
  ExperimentSpec spec;
  BuildSummary build;
  std::vector<std::string> module_reports;
  Evaluation eval;
  double seconds = 0;
};

// `bank_out` (may be null) receives the trained bank, e.g. for report pictures.
ExperimentResult RunExperiment(const Dataset& data, const std::string& source, const ExperimentSpec& spec,
                               const ExperimentOptions& options, ModuleBank* bank_out = nullptr,
                               const std::function<void(long, long)>& progress = nullptr);

}  // namespace grasptune
