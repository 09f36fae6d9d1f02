// grasptune reproduce: both named data sets (cached), the paper's three
// experiments on each, repeated over independent action splits, with the
// action-tuned bank (presets best and paper) and the baselines on the same
// splits, features and test frames; tables of mean +- sd beside the paper's;
// results.json, one predictions CSV per run and report.md.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "features/projection_kernel_choice.h"
#include "cli/cli.h"
#include "cli/reproduce_report.h"
#include "cli/reproduce_robust.h"
#include "dataset/dataset_presets.h"
#include "dataset/generator.h"
#include "experiments/baseline.h"
#include "grasp/grasp_table_json.h"
#include "hand/hand_model.h"
#include "experiments/paper_results.h"
#include "experiments/presets.h"
#include "experiments/protocol.h"
#include "experiments/results_files.h"
#include "experiments/run_cache.h"
#include "util/archive.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"
#include "util/progress.h"
#include "util/sha256.h"
#include "util/version.h"

namespace grasptune {
namespace {

struct ReproduceArgs {
  std::string out = "out", cache = "cache", hand;
  std::string datasets, methods, presets = "best,paper", views, split = "5/5/10", experiments;
  uint64_t seed = 1;
  int threads = 0, repeats = 5, actions = 0, frames = 0, components = 30;
  std::string features = "pca", grasp_table, scatter = "synergy";
  bool quick = false, quiet = false, fresh = false, robust = true;
};

// A named data set from the cache, keyed by a hash of its options, or
// generated and cached.
GenerateOptions DatasetOptions(const std::string& name, const ReproduceArgs& a) {
  GenerateOptions g = DatasetPreset(name);
  g.seed = a.seed;
  g.threads = a.threads;
  if (!a.hand.empty()) g.hand_path = a.hand;
  if (!a.views.empty()) g.azimuths_deg = ParseRange(a.views, "--views");
  if (a.actions > 0) g.actions = a.actions;
  if (a.frames > 0) g.action.frames = a.frames;
  g.action.scatter_model = StringToScatterModel(a.scatter);
  if (!a.grasp_table.empty()) g.grasp_table = std::make_shared<const GraspTable>(LoadGraspTable(a.grasp_table));
  std::string why;
  if (!g.IsValid(&why)) Fail("reproduce: data set '{}': {}", name, why);
  return g;
}

ReproduceDataset LoadDataset(const std::string& name, const GenerateOptions& g, const ReproduceArgs& a) {
  GenerateOptions keyed = g;
  keyed.threads = 0;  // the thread count does not change the data
  const std::string json = keyed.ToJson();
  ReproduceDataset d;
  d.name = name;
  d.options = ParseJson(json);
  d.options_json = json;
  // The options name the hand by its path, or as "default" (whatever file
  // that resolves to): the mesh's content keys the data set and its runs.
  const std::filesystem::path hand = g.hand_path.empty() ? HandModel::DefaultPath() : std::filesystem::path(g.hand_path);
  d.hand_sha256 = Sha256OfFile(hand, "hand model");
  d.cache_key = json + "\nhand sha256 " + d.hand_sha256;
  d.views = g.azimuths_deg;
  d.classes = g.classes;
  // The file name hashes the options, the mesh and the code that generates
  // them: a change of the generator (a scatter model, say) that keeps the
  // options text must not reuse a data set of the old code.
  const std::string file_key = d.cache_key + "\n" + CodeIdentity();
  const auto path = std::filesystem::path(a.cache) /
                    fmt::format("{}-{:016x}.h5", name, Fnv1a64(file_key.data(), file_key.size()));
  d.file = path.string();
  if (std::filesystem::exists(path)) {
    try {
      d.data = ReadDataset(path);
      d.note = fmt::format("{} frames from the cache {}", d.data.size(), path.string());
      return d;
    } catch (const Error& e) {
      std::fprintf(stderr, "reproduce: cached data set unusable (%s); generating it again\n", e.what());
    }
  }
  std::filesystem::create_directories(a.cache);
  const long total = long(g.classes.size() * g.azimuths_deg.size() * g.elevations_deg.size()) * g.actions * g.action.frames;
  ProgressBar bar("generate " + name, total, !a.quiet);
  long shown = 0;
  GenerateSummary summary;
  d.data = GenerateDataset(g, &summary, [&](long done, long) {
    bar.Tick(done - shown);
    shown = done;
  });
  bar.Finish();
  WriteDataset(path, d.data);
  d.note = fmt::format("{} frames generated in {:.1f} s (cached as {})", d.data.size(), summary.seconds, path.string());
  return d;
}

std::vector<MethodSpec> ParseMethods(const ReproduceArgs& a) {
  std::vector<std::string> presets;
  for (const auto& p : SplitList(a.presets)) {
    if (p != "ablation") {
      presets.push_back(p);
      continue;
    }
    presets.push_back("best");  // best, paper, and best with each departure switched off
    for (const auto& n : BankPresetNames())
      if (n != "best") presets.push_back(n);
  }
  if (presets.empty()) Fail("--preset: no preset given (known: {})", fmt::join(BankPresetNames(), ", "));
  for (const auto& p : presets) BankPreset(p);  // throws on an unknown name
  const std::vector<std::string> names = a.methods.empty() ? MethodNames() : SplitList(a.methods);
  std::vector<MethodSpec> out;
  for (const auto& n : names) {
    if (n == "action-tuned") {
      for (const auto& p : presets) out.push_back({n, p});
    } else {
      MakeBaseline(n);  // throws on an unknown name
      out.push_back({n, "best"});
    }
  }
  return out;
}

nlohmann::json OrNull(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json RowJson(const GroupMetrics& g) {
  return {{"class", g.grasp_class},
          {"view", g.all_views ? nlohmann::json(nullptr) : nlohmann::json(g.view)},
          {"frames", g.frames},
          {"rms", Finite(g.rms)},       {"enorm_mean", g.enorm_mean}, {"enorm_std", g.enorm_std},
          {"mae_deg", g.mae_deg},       {"esel_pct", OrNull(g.esel_pct)},
          {"action_class_pct", OrNull(g.action_class_pct)}};
}

void RunReproduce(const ReproduceArgs& a) {
  Stopwatch clock;
  ProtocolOptions options;
  options.repeats = a.repeats;
  options.seed = a.seed;
  options.split = ParseSplit(a.split, "--split");
  options.quick = a.quick;
  options.components = a.components;
  options.features = a.features;
  options.threads = a.threads;
  options.methods = ParseMethods(a);
  std::string why;
  if (!options.IsValid(&why)) Fail("reproduce: {}", why);
  const std::vector<std::string> names = a.datasets.empty() ? DatasetPresetNames() : SplitList(a.datasets);
  if (names.empty()) Fail("--datasets: no data set given (known: {})", fmt::join(DatasetPresetNames(), ", "));
  std::vector<GenerateOptions> generate;  // every option checked before any output
  for (const auto& n : names) generate.push_back(DatasetOptions(n, a));
  std::filesystem::create_directories(a.out);
  CheckWritable(std::filesystem::path(a.out) / "results.json", "output folder");
  // A results.json of an earlier run would name predictions files that this
  // run overwrites: remove it, so the folder never holds a results.json that
  // disagrees with its CSV files (the new one is written, whole, at the end).
  std::filesystem::remove(std::filesystem::path(a.out) / "results.json");

  const std::vector<std::string> wanted = SplitList(a.experiments);
  const std::vector<std::string> known = {"DA-TEST", "DV-TEST-1", "DV-TEST-2", "DV-TEST-2-JITTER", "ANY-VIEW"};
  for (const auto& w : wanted)
    if (std::find(known.begin(), known.end(), w) == known.end())
      Fail("--experiments: unknown experiment '{}' (known: {})", w, fmt::join(known, ", "));
  std::vector<ReproduceDataset> datasets;
  for (size_t i = 0; i < names.size(); ++i) {
    datasets.push_back(LoadDataset(names[i], generate[i], a));
    ReproduceDataset& d = datasets.back();
    std::vector<ExperimentSpec> specs = ExperimentsForViews(d.views, d.classes);
    if (d.views.size() >= 2)
      for (auto& spec : ViewExperiments(d.views)) specs.push_back(std::move(spec));
    for (auto& spec : specs)
      if (wanted.empty() || std::find(wanted.begin(), wanted.end(), spec.name) != wanted.end())
        d.experiments.push_back(std::move(spec));
    if (d.experiments.empty())
      Fail("--experiments: none of {} can run on data set '{}'", a.experiments, d.name);
    std::printf("reproduce: data set %s: %s\n", names[i].c_str(), d.note.c_str());
    // The companions the experiments need: the same actions from jittered
    // views and from one random view each (generated and cached as the data set is).
    const bool need_jitter = std::any_of(d.experiments.begin(), d.experiments.end(),
                                         [](const ExperimentSpec& s) { return s.jittered_training; });
    const bool need_any = std::any_of(d.experiments.begin(), d.experiments.end(),
                                      [](const ExperimentSpec& s) { return s.any_view; });
    if (need_jitter) {
      GenerateOptions g = generate[i];
      g.view_plan = GenerateOptions::ViewPlan::kJittered;
      g.view_jitter_deg = kViewJitterDeg;
      ReproduceDataset c = LoadDataset(names[i] + "-jittered", g, a);
      d.jittered = std::move(c.data);
      d.jittered_file = c.file;
      std::printf("reproduce: data set %s, jittered views: %s\n", names[i].c_str(), c.note.c_str());
    }
    if (need_any) {
      GenerateOptions g = generate[i];
      g.view_plan = GenerateOptions::ViewPlan::kRandom;
      g.random_views = 1;
      ReproduceDataset c = LoadDataset(names[i] + "-anyview", g, a);
      d.any_view = std::move(c.data);
      d.any_view_file = c.file;
      std::printf("reproduce: data set %s, random views: %s\n", names[i].c_str(), c.note.c_str());
    }
  }
  long total_steps = 0, step = 0;
  for (const auto& d : datasets) total_steps += long(d.experiments.size()) * a.repeats;

  // Finished runs are kept in <cache>/runs, keyed by everything that
  // determines them (experiments/run_cache.h): a rerun after an interruption
  // recomputes only the runs that were not finished.
  const std::filesystem::path runs_dir = std::filesystem::path(a.cache) / "runs";
  long reused = 0, computed = 0;
  std::vector<ReproduceEntry> entries;
  for (const auto& d : datasets) {
    const std::string& dataset_key = d.cache_key;
    for (const auto& spec : d.experiments) {
      std::vector<size_t> first(options.methods.size());
      for (size_t m = 0; m < options.methods.size(); ++m) {
        first[m] = entries.size();
        entries.push_back({spec, d.name, options.methods[m], {}});
      }
      for (int r = 0; r < a.repeats; ++r) {
        ++step;
        Stopwatch rc;
        const std::string tag = fmt::format("[{}/{}] {} {} repeat {}/{}", step, total_steps, d.name, spec.name, r + 1,
                                            a.repeats);
        std::vector<std::optional<MethodRun>> got(options.methods.size());
        std::vector<std::filesystem::path> cached(options.methods.size());
        ProtocolOptions here = options;
        // ROBUST on the first repeat only (its perturbed test frames are
        // compared with the same repeat's, so one split suffices): keeps
        // `make reproduce` within its time.
        here.robust = a.robust && r == 0 && RobustApplies(d.name, spec.name);
        ProtocolOptions missing = here;
        missing.methods.clear();
        for (size_t m = 0; m < options.methods.size(); ++m) {
          const RunKey key{d.name, dataset_key, spec, options.methods[m], r, CodeIdentity()};
          cached[m] = runs_dir / RunCacheFileName(key, here);
          std::string why;
          if (!a.fresh) got[m] = LoadCachedRun(cached[m], &why);
          if (got[m] && (!(got[m]->method == options.methods[m]) || got[m]->repeat != r)) {
            why = "it holds another run";
            got[m].reset();
          }
          if (!why.empty())
            std::fprintf(stderr, "reproduce: cached run %s unusable (%s); running it again\n", cached[m].c_str(),
                         why.c_str());
          if (!got[m]) missing.methods.push_back(options.methods[m]);
        }
        const long reused_here = long(options.methods.size() - missing.methods.size());
        if (!missing.methods.empty()) {
          const ExperimentFrames frames{&d.data, spec.jittered_training ? &d.jittered : nullptr,
                                        spec.any_view ? &d.any_view : nullptr};
          std::vector<MethodRun> runs = RunRepeat(frames, d.name + " data set", spec, missing, r, [&](const std::string& s) {
            if (!a.quiet) {
              std::fprintf(stderr, "reproduce: %s: %s\n", tag.c_str(), s.c_str());
              std::fflush(stderr);
            }
          });
          std::filesystem::create_directories(runs_dir);
          size_t next = 0;
          for (size_t m = 0; m < options.methods.size(); ++m) {
            if (got[m]) continue;
            if (next >= runs.size() || !(runs[next].method == options.methods[m]))
              Fail("reproduce: runs of {} {} repeat {} out of order", d.name, spec.name, r);
            SaveCachedRun(cached[m], runs[next]);
            got[m] = std::move(runs[next++]);
          }
        }
        reused += reused_here;
        computed += long(missing.methods.size());
        for (size_t m = 0; m < got.size(); ++m) {
          ReproduceEntry& e = entries[first[m]];
          const std::string rel = fmt::format("{}/{}/{}/repeat-{}.csv", d.name, spec.name, e.method.Slug(), r);
          std::filesystem::create_directories((std::filesystem::path(a.out) / rel).parent_path());
          WritePredictionsCsv(std::filesystem::path(a.out) / rel, got[m]->predictions);
          ReproduceRun rr;
          rr.run = std::move(*got[m]);
          rr.predictions_file = rel;
          // Keep one repeat's frames of the bank for the report's sample sheet; drop the rest.
          if (!(r == 0 && e.method == MethodSpec{"action-tuned", "best"})) {
            rr.run.predictions.clear();
            rr.run.predictions.shrink_to_fit();
          }
          e.runs.push_back(std::move(rr));
        }
        const std::string how =
            reused_here == 0 ? std::string()
            : missing.methods.empty()
                ? fmt::format(", all {} runs reused from the cache", reused_here)
                : fmt::format(", {} of {} runs reused from the cache", reused_here, options.methods.size());
        std::printf("reproduce: %s done in %.1f s (%.1f s so far%s)\n", tag.c_str(), rc.Seconds(), clock.Seconds(),
                    how.c_str());
        std::fflush(stdout);
      }
    }
  }
  const double seconds = clock.Seconds();

  for (const auto& d : datasets)
    for (const auto& spec : d.experiments)
      std::printf("\n%s", FormatSummaryTable(entries, d.name, spec.name).c_str());

  ReportContext ctx{a.out, a.hand, seconds, a.seed, a.quick, a.repeats, a.features, a.components};
  std::vector<std::string> written = WriteReport(ctx, datasets, entries);

  nlohmann::json jd = nlohmann::json::array();
  for (const auto& d : datasets) {
    nlohmann::json j = {{"name", d.name}, {"file", d.file}, {"options", d.options}};
    if (!d.jittered_file.empty()) j["jittered_file"] = d.jittered_file;
    if (!d.any_view_file.empty()) j["any_view_file"] = d.any_view_file;
    jd.push_back(j);
  }
  nlohmann::json je = nlohmann::json::array();
  for (const auto& e : entries) {
    nlohmann::json runs = nlohmann::json::array();
    std::vector<const MethodRun*> ptrs;
    for (const auto& rr : e.runs) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& g : rr.run.groups) rows.push_back(RowJson(g));
      nlohmann::json j = {{"repeat", rr.run.repeat},          {"seed", rr.run.seed},
                          {"split", rr.run.split.ToJson()},    {"predictions", rr.predictions_file},
                          {"rows", rows},                      {"selects", rr.run.selects},
                          {"notes", rr.run.notes},             {"seconds", rr.run.seconds}};
      if (rr.run.selects) j["confusion"] = ConfusionToJson(rr.run.confusion);
      if (!rr.run.perturbed.empty()) {
        nlohmann::json perturbed = nlohmann::json::array();
        for (const auto& p : rr.run.perturbed) {
          nlohmann::json prow = nlohmann::json::array();
          for (const auto& g : p.groups) prow.push_back(RowJson(g));
          perturbed.push_back({{"perturbation", p.perturbation}, {"rows", prow}});
        }
        j["perturbed"] = perturbed;
      }
      runs.push_back(j);
      ptrs.push_back(&rr.run);
    }
    nlohmann::json summary = nlohmann::json::array();
    for (const auto& s : Summarize(ptrs)) {
      const PaperRow* p = FindPaperRow(e.spec.name, s.grasp_class, s.view);
      summary.push_back({{"class", s.grasp_class},
                         {"view", s.all_views ? nlohmann::json(nullptr) : nlohmann::json(s.view)},
                         {"repeats", s.repeats},
                         {"rms_mean", Finite(s.rms_mean)},
                         {"rms_sd", Finite(s.rms_sd)},
                         {"enorm_mean", s.enorm_mean},
                         {"enorm_sd", s.enorm_sd},
                         {"enorm_std_mean", s.enorm_std_mean},
                         {"mae_deg_mean", s.mae_mean},
                         {"mae_deg_sd", s.mae_sd},
                         {"esel_pct_mean", OrNull(s.esel_mean)},
                         {"esel_pct_sd", OrNull(s.esel_sd)},
                         {"action_class_pct_mean", OrNull(s.action_class_mean)},
                         {"action_class_pct_sd", OrNull(s.action_class_sd)},
                         {"paper", p ? nlohmann::json{{"rms", p->rms},
                                                      {"enorm_mean", p->enorm_mean},
                                                      {"enorm_std", p->enorm_std},
                                                      {"esel_pct", OrNull(p->esel_pct)}}
                                     : nlohmann::json(nullptr)}});
    }
    je.push_back({{"name", e.spec.name},
                  {"dataset", e.dataset},
                  {"method", e.method.method},
                  {"preset", e.method.preset},
                  {"module_views", e.spec.module_views},
                  {"test_views", e.spec.test_views},
                  {"train_frames", e.spec.jittered_training
                                       ? fmt::format("jittered views within {:g} deg of each module's", e.spec.view_band_deg)
                                       : std::string("each module's own view")},
                  {"test_frames", e.spec.any_view ? "one random view per test action (no module's view)"
                                                  : "the test views"},
                  {"runs", runs},
                  {"summary", summary}});
  }
  nlohmann::json departures = nlohmann::json::array();
  for (const auto& d : PaperDepartures())
    departures.push_back({{"name", d.name}, {"best", d.ours}, {"paper", d.paper}, {"in_paper", d.in_paper}});
  nlohmann::json j = {{"version", kVersion},   {"seed", a.seed},         {"seconds", seconds},
                      {"repeats", a.repeats},  {"quick", a.quick},       {"split", options.split.ToString()},
                      {"features", options.features}, {"components", options.components},
                      {"kernel", ProjectionKernelName()},
                      {"datasets", jd},        {"experiments", je},      {"paper_departures", departures},
                      {"robust", RobustJson(entries)}};
  WriteFileAtomic(std::filesystem::path(a.out) / "results.json", DumpJson(j, 1) + "\n");
  written.push_back("results.json");
  std::printf("\nreproduce: wrote %s and %zu predictions files into %s\n", fmt::format("{}", fmt::join(written, ", ")).c_str(),
              entries.size() * size_t(a.repeats), a.out.c_str());
  std::printf("reproduce: reused %ld runs from the cache %s, computed %ld\n", reused, runs_dir.c_str(), computed);
  std::printf("reproduce: total %.1f s (%.1f min) with %d threads\n", clock.Seconds(), clock.Seconds() / 60,
              a.threads > 0 ? a.threads : omp_get_max_threads());
}

}  // namespace

void AddReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Reproduce the paper: generate the named data sets (paper, varied; cached), run DA-TEST,\n"
                   "DV-TEST-1 and DV-TEST-2 on each, --repeats times with independent action splits, with the\n"
                   "action-tuned bank (presets best and paper) and the baselines on the same splits and features;\n"
                   "print mean +- sd beside the paper's Tables 3, 5, 6; write results.json, one predictions CSV\n"
                   "per run and report.md into --out.");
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
                  "one switched on too), or ablation (best, paper, paper-strict and every no-<departure>)")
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
  cmd->add_option("--components", a->components, "Features D (the paper's 30)")->capture_default_str();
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
