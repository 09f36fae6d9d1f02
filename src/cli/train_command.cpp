// grasptune train: one module bank (FE + a module per class and view) from a
// data set, with the paper's model selection, saved as one model file.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/cli.h"
#include "dataset/dataset.h"
#include "experiments/bank_builder.h"
#include "experiments/train_request.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/progress.h"

namespace grasptune {
namespace {

struct TrainArgs {
  std::string data, output, classes = "PG,WH", views = "0", split = "5/5/10", mdn_hidden, mdn_kernels, mlp_hidden, mdn_optimizer,
      mdn_select, mdn_skip, preset = "best";
  double elevation = 0;
  uint64_t seed = 1;
  int components = 0, threads = 0;
  std::string features = "pca";
  int mdn_iterations = -1, mlp_iterations = -1, mdn_patience = -1, mlp_patience = -1;
  bool quick = false, quiet = false;
};

void RunTrain(const TrainArgs& a) {
  auto ints = [](const std::string& text, const std::string& option) {
    std::vector<int> v;
    if (!text.empty())
      for (double d : ParseRange(text, option)) v.push_back(int(d));
    return v;
  };
  TrainRequest r;
  r.classes = SplitList(a.classes);
  r.views = ParseRange(a.views, "--views");
  r.elevation = a.elevation;
  const SplitOptions split = ParseSplit(a.split, "--split");
  r.split_train = split.train;
  r.split_validation = split.validation;
  r.split_test = split.test;
  r.seed = a.seed;
  r.components = a.components;
  r.features = a.features;
  r.preset = a.preset;
  r.quick = a.quick;
  r.threads = a.threads;
  r.mdn_hidden = ints(a.mdn_hidden, "--mdn-hidden");
  r.mdn_kernels = ints(a.mdn_kernels, "--mdn-kernels");
  r.mlp_hidden = ints(a.mlp_hidden, "--mlp-hidden");
  r.mdn_optimizer = a.mdn_optimizer;
  r.mdn_select = a.mdn_select;
  r.mdn_skip = a.mdn_skip;
  r.mdn_iterations = a.mdn_iterations;
  r.mlp_iterations = a.mlp_iterations;
  r.mdn_patience = a.mdn_patience;
  r.mlp_patience = a.mlp_patience;
  const BankSpec spec = ToBankSpec(r, CommandLineOptionName);
  CheckWritable(a.output, "model file");

  Stopwatch clock;
  Dataset data = ReadDataset(a.data);
  const long jobs = long(spec.classes.size() * spec.views.size()) *
                    long(spec.train.mdn_hidden.size() * spec.train.mdn_kernels.size() + spec.train.mlp_hidden.size());
  ProgressBar bar("train", jobs, !a.quiet);
  long shown = 0;
  BuildSummary summary;
  ModuleBank bank = BuildBank(data, a.data, spec, &summary, [&](long done, long) {
    bar.Tick(done - shown);
    shown = done;
  });
  bar.Finish();
  bank.Save(a.output);
  for (const auto& line : summary.train.module_reports) std::printf("train: %s\n", line.c_str());
  std::printf("train: %s\n", summary.BriefReport().c_str());
  std::printf("train: wrote %s (%d modules, split %s, seed %llu) in %.1f s\n", a.output.c_str(), bank.num_modules(),
              spec.split.ToString().c_str(), static_cast<unsigned long long>(spec.seed), clock.Seconds());
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  const BankTrainOptions defaults;
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train the action-tuned module bank: features fitted on the training frames, then per\n"
      "(class, view) an inverse model (a linear skip path plus an MDN over the grid H in {5,7,9} x\n"
      "K in {3..10}) and a forward MLP (L in {5,7,9}, RProp, lowest validation error). Splits by action.");
  cmd->add_option("data", a->data, "Data set (HDF5, from 'grasptune generate')")->required();
  cmd->add_option("-o,--output", a->output, "Model file to write")->required();
  cmd->add_option("--classes", a->classes, "Grasp classes, comma separated")->capture_default_str();
  cmd->add_option("--views", a->views, "Module view azimuths: start:step:stop or a comma list")->capture_default_str();
  cmd->add_option("--elevation", a->elevation, "View elevation of the modules (degrees)")->capture_default_str();
  cmd->add_option("--split", a->split, "Actions per class for training/validation/test")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the split, the PCA and every training job")->capture_default_str();
  cmd->add_option("--components", a->components, "Number of features D; 0: the preset's (best 50, paper the paper's 30)")->capture_default_str();
  cmd->add_option("--features", a->features, FeatureHelp())->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--mdn-iterations", a->mdn_iterations, fmt::format("Cap on SCG iterations per MDN (default {})", defaults.mdn.optimizer_options.max_iterations));
  cmd->add_option("--mlp-iterations", a->mlp_iterations, fmt::format("Cap on RProp iterations per forward MLP (default {})", defaults.mlp.optimizer_options.max_iterations));
  cmd->add_option("--mdn-patience", a->mdn_patience, "Early-stopping patience of the MDNs (iterations; 0: off)");
  cmd->add_option("--mlp-patience", a->mlp_patience, "Early-stopping patience of the forward MLPs (0: off)");
  cmd->add_option("--mdn-hidden", a->mdn_hidden, "MDN hidden-unit grid (default 5,7,9)");
  cmd->add_option("--mdn-kernels", a->mdn_kernels, "MDN kernel grid (default 3:1:10)");
  cmd->add_option("--mlp-hidden", a->mlp_hidden, "Forward MLP hidden-unit grid (default 5,7,9)");
  cmd->add_option("--mdn-optimizer", a->mdn_optimizer, "MDN optimizer: scg (default), rprop or adam");
  cmd->add_option("--mdn-select", a->mdn_select,
                  "How the MDN grid point is chosen: 'estimate' (lowest validation error of the estimate, "
                  "preset best's rule) or 'likelihood' (highest validation likelihood, the paper's rule); "
                  "default: the preset's");
  cmd->add_option("--mdn-skip", a->mdn_skip,
                  "The inverse models' linear skip path: 'shared' (a ridge map on the pooled frames, corrected "
                  "per module; preset best's), 'module' (each module's own ridge map) or 'none' (the MDN alone, "
                  "the paper's); default: the preset's");
  cmd->add_option("--preset", a->preset,
                  "Training configuration: 'best' (grasptune's defaults) or 'paper' (the paper's: every "
                  "departure of best switched off); the options above override it")
      ->capture_default_str();
  cmd->add_flag("--quick", a->quick, "One grid point per network (H=9, K=4, L=9): for smoke tests");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a] { RunTrain(*a); });
}

}  // namespace grasptune
