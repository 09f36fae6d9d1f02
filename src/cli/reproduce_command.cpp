// grasptune reproduce: the paper's data set (cached), its three experiments
// with the full model-selection grid, our tables beside the paper's, and the
// result files of the issue (results.json, predictions.csv, report.md).
#include <omp.h>

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "cli/cli.h"
#include "cli/reproduce_report.h"
#include "dataset/generator.h"
#include "experiments/experiment.h"
#include "experiments/results_files.h"
#include "util/archive.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/progress.h"
#include "util/version.h"

namespace grasptune {
namespace {

struct ReproduceArgs {
  std::string out = "out", cache = "cache", hand;
  uint64_t seed = 1;
  int threads = 0;
  bool quick = false, quiet = false;
};

// The paper's data set from the cache, keyed by a hash of its options, or
// generated (about 10 s) and cached.
Dataset PaperDataset(const ReproduceArgs& a, std::string* note) {
  GenerateOptions g;  // defaults: PG, WH x 9 views x 20 actions x 60 frames
  g.seed = a.seed;
  g.threads = a.threads;
  if (!a.hand.empty()) g.hand_path = a.hand;
  std::string why;
  if (!g.IsValid(&why)) Fail("reproduce: {}", why);
  GenerateOptions keyed = g;
  keyed.threads = 0;  // the thread count does not change the data
  const std::string json = keyed.ToJson();
  const auto path = std::filesystem::path(a.cache) / fmt::format("paper-{:016x}.h5", Fnv1a64(json.data(), json.size()));
  if (std::filesystem::exists(path)) {
    try {
      Dataset d = ReadDataset(path);
      *note = fmt::format("Data set: {} frames from the cache {}.", d.size(), path.string());
      return d;
    } catch (const Error& e) {
      std::fprintf(stderr, "reproduce: cached data set unusable (%s); generating it again\n", e.what());
    }
  }
  std::filesystem::create_directories(a.cache);
  const long total = long(g.classes.size() * g.azimuths_deg.size() * g.elevations_deg.size()) * g.actions * g.action.frames;
  ProgressBar bar("generate", total, !a.quiet);
  long shown = 0;
  GenerateSummary summary;
  Dataset d = GenerateDataset(g, &summary, [&](long done, long) {
    bar.Tick(done - shown);
    shown = done;
  });
  bar.Finish();
  WriteDataset(path, d);
  std::printf("reproduce: %s; cached as %s\n", summary.BriefReport().c_str(), path.string().c_str());
  *note = fmt::format("Data set: {} frames generated in {:.1f} s (cached as {}).", d.size(), summary.seconds,
                      path.string());
  return d;
}

void RunReproduce(const ReproduceArgs& a) {
  Stopwatch clock;
  std::filesystem::create_directories(a.out);
  CheckWritable(std::filesystem::path(a.out) / "results.json", "output folder");
  std::string note;
  const Dataset data = PaperDataset(a, &note);
  std::printf("reproduce: %s\n", note.c_str());

  ExperimentOptions options;
  options.seed = a.seed;
  options.train.threads = a.threads;
  options.estimate.threads = a.threads;
  if (a.quick) {
    options.train.UseQuickGrid();
    options.train.mdn.optimizer_options.max_iterations = 100;
    options.train.mlp.optimizer_options.max_iterations = 150;
  }
  std::vector<ExperimentResult> results;
  for (const auto& spec : PaperExperiments()) {
    const long jobs = long(spec.classes.size() * spec.module_views.size()) *
                      long(options.train.mdn_hidden.size() * options.train.mdn_kernels.size() +
                           options.train.mlp_hidden.size());
    ProgressBar bar(spec.name, jobs, !a.quiet);
    long shown = 0;
    results.push_back(RunExperiment(data, "paper data set", spec, options, nullptr, [&](long done, long) {
      bar.Tick(done - shown);
      shown = done;
    }));
    bar.Finish();
    const ExperimentResult& r = results.back();
    std::printf("\n%s", FormatComparisonTable(spec.name, r.eval.groups).c_str());
    std::printf("%s: %s; %zu test frames\n", spec.name.c_str(), r.build.BriefReport().c_str(),
                r.eval.predictions.size());
    std::fflush(stdout);
  }
  const double seconds = clock.Seconds();

  ReportContext ctx{a.out, &data, a.hand, seconds, a.seed, a.quick, note};
  std::vector<std::string> written = WriteReport(ctx, results);
  nlohmann::json experiments = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& g : r.eval.groups) rows.push_back(GroupToJson(r.spec.name, g));
    experiments.push_back({{"name", r.spec.name},
                           {"predictions", r.spec.name + "/predictions.csv"},
                           {"module_views", r.spec.module_views},
                           {"test_views", r.spec.test_views},
                           {"rows", rows},
                           {"confusion", ConfusionToJson(r.eval.confusion)},
                           {"modules", r.module_reports},
                           {"train_seconds", r.build.seconds},
                           {"seconds", r.seconds}});
  }
  nlohmann::json j = {{"version", kVersion}, {"seed", a.seed},     {"seconds", seconds},
                      {"quick", a.quick},    {"dataset", note},     {"experiments", experiments}};
  WriteFileAtomic(std::filesystem::path(a.out) / "results.json", j.dump(2) + "\n");
  written.push_back("results.json");
  std::printf("\nreproduce: wrote %s into %s\n", fmt::format("{}", fmt::join(written, ", ")).c_str(), a.out.c_str());
  std::printf("reproduce: total %.1f s (%.1f min) with %d threads\n", clock.Seconds(), clock.Seconds() / 60,
              a.threads > 0 ? a.threads : omp_get_max_threads());
}

}  // namespace

void AddReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Reproduce the paper: generate its data set (PG, WH x 9 views x 20 actions x 60 frames; cached),\n"
                   "run DA-TEST, DV-TEST-1 and DV-TEST-2 with the full model-selection grid, print Tables 3, 5, 6\n"
                   "beside the paper's and write results.json, predictions.csv and report.md into --out.");
  cmd->add_option("--out", a->out, "Output folder")->capture_default_str();
  cmd->add_option("--cache", a->cache, "Folder for the generated data set")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the data, the splits and the training")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--hand", a->hand, "Hand model (glTF; default data/hand/right.glb)");
  cmd->add_flag("--quick", a->quick, "One grid point per network and short training (a smoke test, not the paper)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bars");
  cmd->callback([a] { RunReproduce(*a); });
}

}  // namespace grasptune
