// Reproduce (reproduce.h): data sets, then every (data set, experiment,
// repeat) with every method, each run from the cache when finished before.
#include "reproduce/reproduce.h"

#include <omp.h>

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "dataset/dataset_presets.h"
#include "experiments/augmented_frames.h"
#include "experiments/results_files.h"
#include "experiments/run_cache.h"
#include "reproduce/reproduce_parts.h"
#include "reproduce/reproduce_robust.h"
#include "reproduce/results_page.h"
#include "util/atomic_file.h"
#include "util/json_text.h"
#include "util/progress.h"

namespace grasptune {
namespace {

const std::vector<std::string>& KnownExperiments() {
  static const std::vector<std::string> known = {"DA-TEST", "DV-TEST-1", "DV-TEST-2", "DV-TEST-2-JITTER", "ANY-VIEW"};
  return known;
}

// The data set and the companions its experiments need: the same actions
// from jittered views and from one random view each (cached as it is).
ReproduceDataset PrepareDataset(const std::string& name, const GenerateOptions& generate,
                                const ReproduceOptions& a, const ReproduceProgress& progress) {
  auto say = [&](std::string line) {
    if (progress) progress({ReproduceEvent::Kind::kDataset, std::move(line)});
  };
  ReproduceDataset d = LoadReproduceDataset(name, generate, a, progress);
  std::vector<ExperimentSpec> specs = ExperimentsForViews(d.views, d.classes);
  if (d.views.size() >= 2)
    for (auto& spec : ViewExperiments(d.views)) specs.push_back(std::move(spec));
  for (auto& spec : specs)
    if (a.experiments.empty() || std::find(a.experiments.begin(), a.experiments.end(), spec.name) != a.experiments.end())
      d.experiments.push_back(std::move(spec));
  if (d.experiments.empty())
    Fail("experiments: none of {} can run on data set '{}'", fmt::join(a.experiments, ","), d.name);
  say(fmt::format("data set {}: {}", name, d.note));
  const bool need_jitter = std::any_of(d.experiments.begin(), d.experiments.end(),
                                       [](const ExperimentSpec& s) { return s.jittered_training; });
  const bool need_any =
      std::any_of(d.experiments.begin(), d.experiments.end(), [](const ExperimentSpec& s) { return s.any_view; });
  if (need_jitter) {
    GenerateOptions g = generate;
    g.view_plan = GenerateOptions::ViewPlan::kJittered;
    g.view_jitter_deg = kViewJitterDeg;
    ReproduceDataset c = LoadReproduceDataset(name + "-jittered", g, a, progress);
    d.jittered = std::move(c.data);
    d.jittered_file = c.file;
    say(fmt::format("data set {}, jittered views: {}", name, c.note));
  }
  if (need_any) {
    GenerateOptions g = generate;
    g.view_plan = GenerateOptions::ViewPlan::kRandom;
    g.random_views = 1;
    ReproduceDataset c = LoadReproduceDataset(name + "-anyview", g, a, progress);
    d.any_view = std::move(c.data);
    d.any_view_file = c.file;
    say(fmt::format("data set {}, random views: {}", name, c.note));
  }
  return d;
}

}  // namespace

ReproduceSummary Reproduce(const ReproduceOptions& a, const ReproduceProgress& progress,
                           const std::function<bool()>& cancelled) {
  Stopwatch clock;
  auto check_cancelled = [&] {
    if (cancelled && cancelled()) throw ReproduceCancelled("reproduce: cancelled");
  };
  std::string why;
  if (!IsValid(a, &why)) Fail("reproduce: {}", why);
  ProtocolOptions options;
  options.repeats = a.repeats;
  options.seed = a.seed;
  options.split = SplitOf(a);
  options.quick = a.quick;
  options.components = a.components;
  options.features = a.features;
  options.threads = a.threads;
  options.methods = ReproduceMethods(a);
  if (!options.IsValid(&why)) Fail("reproduce: {}", why);
  const std::vector<std::string> names = a.datasets.empty() ? DatasetPresetNames() : a.datasets;
  std::vector<GenerateOptions> generate;  // every option checked before any output
  for (const auto& n : names) generate.push_back(ReproduceDatasetOptions(n, a));
  for (const auto& w : a.experiments)
    if (std::find(KnownExperiments().begin(), KnownExperiments().end(), w) == KnownExperiments().end())
      Fail("experiments: unknown experiment '{}' (known: {})", w, fmt::join(KnownExperiments(), ", "));
  const std::filesystem::path out = a.out, cache = a.cache;
  std::filesystem::create_directories(out);
  CheckWritable(out / "results.json", "output folder");
  // A results.json of an earlier run would name predictions files that this
  // run overwrites: remove it, so the folder never holds a results.json that
  // disagrees with its CSV files (the new one is written, whole, at the end).
  std::filesystem::remove(out / "results.json");

  std::vector<ReproduceDataset> datasets;
  for (size_t i = 0; i < names.size(); ++i) {
    check_cancelled();
    datasets.push_back(PrepareDataset(names[i], generate[i], a, progress));
  }
  long total_steps = 0, step = 0;
  for (const auto& d : datasets) total_steps += long(d.experiments.size()) * a.repeats;

  // Finished runs are kept in <cache>/runs, keyed by everything that
  // determines them (experiments/run_cache.h): a rerun after an interruption
  // recomputes only the runs that were not finished.
  ReproduceSummary summary;
  summary.runs_dir = cache / "runs";
  const std::filesystem::path& runs_dir = summary.runs_dir;
  std::vector<ReproduceEntry> entries;
  for (const auto& d : datasets) {
    // The augmented training frames of this data set's experiments and
    // repeats, each computed once (experiments/augmented_frames.h).
    AugmentedFrameCache augmented;
    for (size_t e = 0; e < d.experiments.size(); ++e) {
      const ExperimentSpec& spec = d.experiments[e];
      // The frames of the grid no later experiment trains on are let go (a
      // frame is 13 kB, a repeat's frames of one data set near 80 MB).
      if (std::all_of(d.experiments.begin() + long(e), d.experiments.end(),
                      [](const ExperimentSpec& s) { return s.jittered_training; }))
        augmented.Release(d.data);
      std::vector<size_t> first(options.methods.size());
      for (size_t m = 0; m < options.methods.size(); ++m) {
        first[m] = entries.size();
        entries.push_back({spec, d.name, options.methods[m], {}});
      }
      for (int r = 0; r < a.repeats; ++r) {
        check_cancelled();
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
          const RunKey key{d.name, d.cache_key, spec, options.methods[m], r, CodeIdentity()};
          cached[m] = runs_dir / RunCacheFileName(key, here);
          std::string unusable;
          if (!a.fresh) got[m] = LoadCachedRun(cached[m], &unusable);
          if (got[m] && (!(got[m]->method == options.methods[m]) || got[m]->repeat != r)) {
            unusable = "it holds another run";
            got[m].reset();
          }
          if (!unusable.empty() && progress)
            progress({ReproduceEvent::Kind::kWarning,
                      fmt::format("cached run {} unusable ({}); running it again", cached[m].string(), unusable)});
          if (!got[m]) missing.methods.push_back(options.methods[m]);
        }
        const long reused_here = long(options.methods.size() - missing.methods.size());
        if (!missing.methods.empty()) {
          const ExperimentFrames frames{&d.data, spec.jittered_training ? &d.jittered : nullptr,
                                        spec.any_view ? &d.any_view : nullptr, &augmented};
          std::vector<MethodRun> runs =
              RunRepeat(frames, d.name + " data set", spec, missing, r, [&](const std::string& s) {
                if (progress) progress({ReproduceEvent::Kind::kStatus, fmt::format("{}: {}", tag, s)});
                check_cancelled();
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
        summary.runs_reused += reused_here;
        summary.runs_computed += long(missing.methods.size());
        for (size_t m = 0; m < got.size(); ++m) {
          ReproduceEntry& e = entries[first[m]];
          const std::string rel = fmt::format("{}/{}/{}/repeat-{}.csv", d.name, spec.name, e.method.Slug(), r);
          std::filesystem::create_directories((out / rel).parent_path());
          WritePredictionsCsv(out / rel, got[m]->predictions);
          ++summary.predictions_files;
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
        if (progress)
          progress({ReproduceEvent::Kind::kRepeatDone,
                    fmt::format("{} done in {:.1f} s ({:.1f} s so far{})", tag, rc.Seconds(), clock.Seconds(), how),
                    step, total_steps});
      }
    }
  }
  const double seconds = clock.Seconds();
  for (const auto& d : datasets)
    for (const auto& spec : d.experiments) summary.tables.push_back(FormatSummaryTable(entries, d.name, spec.name));

  const ReportContext ctx{out, a.hand, seconds, a.seed, a.quick, a.repeats, a.features, a.components};
  summary.written = WriteReport(ctx, datasets, entries);
  WriteFileAtomic(out / "results.md", ResultsPageText(ctx, options.split.ToString(), datasets, entries));
  summary.written.push_back("results.md");
  summary.results = ReproduceResultsJson(a, options, seconds, datasets, entries);
  WriteFileAtomic(out / "results.json", DumpJson(summary.results, 1) + "\n");
  summary.written.push_back("results.json");
  summary.threads = a.threads > 0 ? a.threads : omp_get_max_threads();
  summary.seconds = clock.Seconds();
  return summary;
}

}  // namespace grasptune
