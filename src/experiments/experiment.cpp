#include "experiments/experiment.h"

#include "util/progress.h"

namespace grasptune {

std::vector<ExperimentSpec> PaperExperiments() {
  return {
      {"DA-TEST", {"PG", "WH"}, {0}, {0}, true},
      {"DV-TEST-1", {"PG"}, {-80, -60, -40, -20, 0, 20, 40, 60, 80}, {-80, -60, -40, -20, 0, 20, 40, 60, 80}, true},
      {"DV-TEST-2", {"PG"}, {-80, -40, 0, 40, 80}, {-60, -20, 20, 60}, false},
  };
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
