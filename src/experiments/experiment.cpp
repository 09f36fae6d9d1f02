#include "experiments/experiment.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/progress.h"

namespace grasptune {

std::vector<ExperimentSpec> PaperExperiments() {
  return {
      {"DA-TEST", {"PG", "WH"}, {0}, {0}, true},
      {"DV-TEST-1", {"PG"}, {-80, -60, -40, -20, 0, 20, 40, 60, 80}, {-80, -60, -40, -20, 0, 20, 40, 60, 80}, true},
      {"DV-TEST-2", {"PG"}, {-80, -40, 0, 40, 80}, {-60, -20, 20, 60}, false},
  };
}

std::vector<ExperimentSpec> ExperimentsForViews(std::vector<double> views, const std::vector<std::string>& classes) {
  if (views.empty()) Fail("experiments: no views");
  std::sort(views.begin(), views.end());
  std::vector<ExperimentSpec> out;
  const bool has_wh = std::find(classes.begin(), classes.end(), "WH") != classes.end();
  const bool has_pg = std::find(classes.begin(), classes.end(), "PG") != classes.end();
  if (!has_pg) Fail("experiments: the data set needs the class PG");
  // DA-TEST at the view nearest 0 (0 itself in the paper's set).
  double front = views.front();
  for (double v : views)
    if (std::abs(v) < std::abs(front)) front = v;
  if (has_wh) out.push_back({"DA-TEST", {"PG", "WH"}, {front}, {front}, true});
  out.push_back({"DV-TEST-1", {"PG"}, views, views, true});
  // DV-TEST-2: modules at every other view from the first, tested on the rest
  // (the paper's 0, +-40, +-80 and +-20, +-60 for its nine views).
  if (views.size() >= 2) {
    ExperimentSpec e{"DV-TEST-2", {"PG"}, {}, {}, false};
    for (size_t i = 0; i < views.size(); ++i) (i % 2 == 0 ? e.module_views : e.test_views).push_back(views[i]);
    out.push_back(e);
  }
  return out;
}

std::vector<ExperimentSpec> ViewExperiments(std::vector<double> views) {
  std::vector<ExperimentSpec> out;
  for (ExperimentSpec& e : ExperimentsForViews(views, {"PG"})) {
    if (e.name == "DV-TEST-2") {
      e.name = "DV-TEST-2-JITTER";
      e.jittered_training = true;
      e.view_band_deg = kViewJitterDeg;
      out.push_back(e);
    }
    if (e.name == "DV-TEST-1") {
      e.name = "ANY-VIEW";
      e.jittered_training = true;
      e.view_band_deg = kViewJitterDeg;
      e.any_view = true;
      e.test_views.clear();
      e.esel_applies = false;
      out.push_back(e);
    }
  }
  return out;
}

ExperimentResult RunExperiment(const Dataset& data, const std::string& source, const ExperimentSpec& spec,
                               const ExperimentOptions& options, ModuleBank* bank_out,
                               const std::function<void(long, long)>& progress) {
  Stopwatch clock;
  BankSpec b;
  b.classes = spec.classes;
  b.views = spec.module_views;
  b.split = options.split;
  b.seed = options.seed;
  b.components = options.components;
  b.train = options.train;
  ExperimentResult r;
  r.spec = spec;
  ModuleBank bank = BuildBank(data, source, b, &r.build, progress);
  r.module_reports = r.build.train.module_reports;
  r.eval = EvaluateBank(bank, data, source, spec.classes, spec.test_views, options.estimate);
  r.seconds = clock.Seconds();
  if (bank_out) *bank_out = std::move(bank);
  return r;
}

}  // namespace grasptune
