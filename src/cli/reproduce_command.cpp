// grasptune reproduce: the command line of Reproduce (reproduce/reproduce.h):
// its options parsed, its progress and summary printed.
#include <cstdio>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/cli.h"
#include "reproduce/reproduce.h"
#include "util/error.h"
#include "util/progress.h"

namespace grasptune {
namespace {

struct ReproduceArgs {
  std::string out = "out", cache = "cache", hand;
  std::string datasets, methods, presets = "best,paper", views, split = "5/5/10", experiments;
  uint64_t seed = 1;
  int threads = 0, repeats = 5, actions = 0, frames = 0, components = 0;
  std::string features = "pca", grasp_table, scatter = "synergy";
  bool quick = false, quiet = false, fresh = false, robust = true;
};

ReproduceOptions OptionsFrom(const ReproduceArgs& a) {
  ReproduceOptions o;
  o.out = a.out;
  o.cache = a.cache;
  o.hand = a.hand;
  const SplitOptions split = ParseSplit(a.split, "--split");
  o.split_train = split.train, o.split_validation = split.validation, o.split_test = split.test;
  if (!a.datasets.empty()) {
    o.datasets = SplitList(a.datasets);
    if (o.datasets.empty()) Fail("--datasets: no data set given");
  }
  o.methods = SplitList(a.methods);
  o.presets = SplitList(a.presets);
  o.experiments = SplitList(a.experiments);
  if (!a.views.empty()) o.views = ParseRange(a.views, "--views");
  o.seed = a.seed;
  o.repeats = a.repeats;
  o.actions = a.actions;
  o.frames = a.frames;
  o.components = a.components;
  o.features = a.features;
  o.grasp_table = a.grasp_table;
  o.scatter = a.scatter;
  o.threads = a.threads;
  o.quick = a.quick;
  o.fresh = a.fresh;
  o.robust = a.robust;
  return o;
}

void RunReproduce(const ReproduceArgs& a) {
  std::map<std::string, std::unique_ptr<ProgressBar>> bars;  // per data set being generated
  std::map<std::string, long> shown;
  auto progress = [&](const ReproduceEvent& e) {
    switch (e.kind) {
      case ReproduceEvent::Kind::kGenerating: {
        auto& bar = bars[e.text];
        if (!bar) bar = std::make_unique<ProgressBar>("generate " + e.text, e.total, !a.quiet);
        bar->Tick(e.done - shown[e.text]);
        shown[e.text] = e.done;
        if (e.done >= e.total) bar->Finish();
        break;
      }
      case ReproduceEvent::Kind::kDataset:
      case ReproduceEvent::Kind::kRepeatDone:
        std::printf("reproduce: %s\n", e.text.c_str());
        std::fflush(stdout);
        break;
      case ReproduceEvent::Kind::kStatus:
        if (!a.quiet) {
          std::fprintf(stderr, "reproduce: %s\n", e.text.c_str());
          std::fflush(stderr);
        }
        break;
      case ReproduceEvent::Kind::kWarning:
        std::fprintf(stderr, "reproduce: %s\n", e.text.c_str());
        break;
    }
  };
  const ReproduceSummary s = Reproduce(OptionsFrom(a), progress);
  for (const auto& table : s.tables) std::printf("\n%s", table.c_str());
  std::printf("\nreproduce: wrote %s and %zu predictions files into %s\n", fmt::format("{}", fmt::join(s.written, ", ")).c_str(),
              s.predictions_files, a.out.c_str());
  std::printf("reproduce: reused %ld runs from the cache %s, computed %ld\n", s.runs_reused, s.runs_dir.c_str(),
              s.runs_computed);
  std::printf("reproduce: total %.1f s (%.1f min) with %d threads\n", s.seconds, s.seconds / 60, s.threads);
}

}  // namespace
void AddReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Reproduce the paper: generate the named data sets (paper, varied; cached), run DA-TEST,\n"
                   "DV-TEST-1, DV-TEST-2, DV-TEST-2-JITTER and ANY-VIEW on each (and ROBUST on paper), --repeats\n"
                   "times with independent action splits, with the action-tuned bank (presets best and paper)\n"
                   "and the baselines on the same splits and features; print mean +- sd beside the paper's\n"
                   "Tables 3, 5, 6; write results.json, results.md, report.md and one predictions CSV per run\n"
                   "into --out.");
  cmd->add_option("--out", a->out, "Output folder")->capture_default_str();
  cmd->add_option("--cache", a->cache, "Folder for the generated data sets")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the data, the splits and the training")->capture_default_str();
  cmd->add_option("--repeats", a->repeats, "Independent action splits (and training seeds) per experiment")
      ->capture_default_str();
  cmd->add_option("--datasets", a->datasets, "Comma list of named data sets (default: all: paper, varied)");
  cmd->add_option("--methods", a->methods,
                  "Comma list of methods (default: all: action-tuned, soft, sequence, fallback, blend, peak, oracle, global-mdn, ridge, knn, mean-pose)");
  cmd->add_option("--preset", a->presets,
                  "Comma list of presets of action-tuned: best, paper, paper-strict (the MDN alone), no-<departure> "
                  "(best with that one departure from the paper switched off), paper+<departure> (paper with that "
                  "one switched on too), no-<a>+no-<b> (best with each of those switched off), or ablation (best, paper, paper-strict and every no-<departure>)")
      ->capture_default_str();
  cmd->add_option("--experiments", a->experiments, "Comma list of experiments (default: all: DA-TEST, DV-TEST-1, DV-TEST-2, DV-TEST-2-JITTER, ANY-VIEW)");
  cmd->add_option("--split", a->split, "Actions per class for training/validation/test")->capture_default_str();
  cmd->add_option("--views", a->views, "Data set view azimuths instead of the preset's (start:step:stop or a list)");
  cmd->add_option("--actions", a->actions, "Actions per class instead of the preset's (small runs, tests)");
  cmd->add_option("--frames", a->frames, "Frames per action instead of the preset's (small runs, tests)");
  cmd->add_option("--scatter", a->scatter,
                  "Posture scatter of the data sets' repeats: synergy (along postural synergies) or independent "
                  "(each angle on its own, as earlier versions)")
      ->check(CLI::IsMember({"synergy", "independent"}))
      ->capture_default_str();
  cmd->add_option("--components", a->components, "Features D of every method; 0: each preset's (best 50 and the methods on its features, paper the paper's 30)")->capture_default_str();
  cmd->add_option("--features", a->features, FeatureHelp())->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--hand", a->hand, "Hand model (glTF; default data/hand/right.glb)");
  cmd->add_option("--grasp-table", a->grasp_table,
                  "JSON grasp table (docs/grasp-tables.md) whose classes replace the built-in ones of the "
                  "same name (the data sets' PG and WH) or add to them");
  cmd->add_flag("--quick", a->quick, "One grid point per network and short training (a smoke test, not the paper)");
  cmd->add_flag("!--no-robust", a->robust,
                "Skip ROBUST (DA-TEST and DV-TEST-1 of `paper` with perturbed test frames, every method)");
  cmd->add_flag("--fresh", a->fresh,
                "Recompute every run even where --cache holds it finished (data sets are still reused)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress lines");
  cmd->callback([a] { RunReproduce(*a); });
}

}  // namespace grasptune
