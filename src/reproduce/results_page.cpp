#include "reproduce/results_page.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/paper_results.h"
#include "experiments/presets.h"
#include "util/version.h"

namespace grasptune {
namespace {

constexpr const char* kMethods[][2] = {
    {"action-tuned",
     "the bank of modules, one per (class, view), selection by the forward models' reconstruction error; preset "
     "`best` (grasptune's defaults) and `paper` (the paper's configuration: every departure below switched off but "
     "the one marked, without which the MDN alone is barely better than the mean pose; `paper-strict` switches "
     "that one off too)"},
    {"soft", "every module's candidate weighted by softmax(-err / T), T chosen on the validation actions"},
    {"sequence",
     "the modules decoded over each whole test action (Viterbi): one class per action, a view that moves at most "
     "to a neighbouring module's between frames, its cost chosen on validation"},
    {"fallback",
     "action-tuned, but the pooled ridge estimate on frames where every module's error exceeds the largest it gave "
     "on its own validation frames"},
    {"blend",
     "action-tuned, its candidate blended with that of the selected module's better-reconstructing neighbour in "
     "view (same class), weights inverse to their reconstruction errors"},
    {"peak", "action-tuned with Bishop's eq. 48 read-out: each module's candidate is the mean of its kernel of "
             "largest prior / sigma^16, not of largest prior"},
    {"oracle", "the candidate of the frame's own module (the nearest view's where none was trained): the bound of "
               "selection"},
    {"global-mdn", "one inverse model on the pooled training frames of all modules, trained as a module is: no "
                   "action tuning"},
    {"ridge", "one linear map on the pooled training frames, lambda chosen on validation"},
    {"knn", "the mean pose of the k nearest training frames in feature space, k chosen on validation"},
    {"mean-pose", "the training mean"},
};

constexpr const char* kMeasures =
    "- **RMS** per (class, view) test set: sum ||t - t_hat||^2 / sum ||t - t_bar||^2, t_bar the mean test pose "
    "(the paper's definition; 1 is as good as predicting the mean).\n"
    "- **E_SEL**: the percentage of frames whose own module did not give the lowest error (methods that select "
    "a module, experiments tested at the modules' views).\n"
    "- **MAE**: the mean absolute angle error over the frames and the 16 angles, in degrees (the paper gives no "
    "such figure).\n"
    "- Only RMS and E_SEL compare with the paper: its E_NORM has no stated unit.\n"
    "- A row's figure is the mean over the experiment's test sets of each test set's mean over the repeats; in "
    "brackets the smallest and largest test set.\n";

struct Cell {
  double mean = 0, lo = 0, hi = 0;
  int n = 0;
  void Add(double v) {
    lo = n == 0 ? v : std::min(lo, v);
    hi = n == 0 ? v : std::max(hi, v);
    mean += (v - mean) / ++n;
  }
  std::string Text(const char* format) const {
    if (n == 0) return "-";
    const std::string m = fmt::format(fmt::runtime(format), mean);
    return n == 1 ? m : fmt::format("{} ({}-{})", m, fmt::format(fmt::runtime(format), lo),
                                    fmt::format(fmt::runtime(format), hi));
  }
};

std::string ExperimentTable(const ReproduceDataset& d, const ExperimentSpec& spec,
                            const std::vector<ReproduceEntry>& entries) {
  std::string md = "| method | RMS | E_SEL % | MAE (deg) |\n|---|---:|---:|---:|\n";
  Cell paper_rms, paper_esel;
  bool first = true;
  for (const auto& e : entries) {
    if (e.dataset != d.name || e.spec.name != spec.name || e.runs.empty()) continue;
    std::vector<const MethodRun*> runs;
    for (const auto& rr : e.runs) runs.push_back(&rr.run);
    Cell rms, esel, mae;
    for (const auto& s : Summarize(runs)) {
      if (std::isfinite(s.rms_mean)) rms.Add(s.rms_mean);
      if (s.esel_mean) esel.Add(*s.esel_mean);
      mae.Add(s.mae_mean);
      if (first)
        if (const PaperRow* p = FindPaperRow(spec.name, s.grasp_class, s.view)) {
          paper_rms.Add(p->rms);
          if (p->esel_pct) paper_esel.Add(*p->esel_pct);
        }
    }
    first = false;
    md += fmt::format("| {} | {} | {} | {} |\n", e.method.Label(), rms.Text("{:.3f}"), esel.Text("{:.1f}"),
                      mae.Text("{:.2f}"));
  }
  if (paper_rms.n > 0) md += fmt::format("| paper | {} | {} | |\n", paper_rms.Text("{:.2f}"), paper_esel.Text("{:.0f}"));
  return md;
}

}  // namespace

std::string ResultsPageText(const ReportContext& ctx, const std::string& split,
                            const std::vector<ReproduceDataset>& datasets, const std::vector<ReproduceEntry>& entries) {
  std::string md = fmt::format(
      "# Results\n\n"
      "What `grasptune reproduce` measured. The run writes this page into its output folder as `results.md`; "
      "`make reproduce` copies it to `docs/results.md`, which is never edited by hand (the next section says how "
      "the run behind it was made). What the figures say, and where grasptune falls short, is in "
      "[findings.md](findings.md); every test set, the pictures and what each method chose are in the run's "
      "`report.md`.\n\n"
      "## How it was run\n\n"
      "grasptune {}, seed {}, {} grid, {} repeat{} (independent action splits and training seeds), split {} "
      "(training / validation / test actions per class), features `{}` (D = {}). Every method of a repeat sees the "
      "same split, features and test frames.\n\n",
      kVersion, ctx.seed, ctx.quick ? "quick (one point per network, short training)" : "the full", ctx.repeats,
      ctx.repeats == 1 ? "" : "s", split, ctx.features, ComponentsText(ctx.components));
  md += "| data set | classes | views (degrees) | actions per class | frames per action | frames |\n"
        "|---|---|---|---:|---:|---:|\n";
  for (const auto& d : datasets)
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", d.name, fmt::join(d.classes, ", "),
                      fmt::join(d.views, ", "), d.options.value("actions", 0),
                      d.options.value("frames", 0), d.data.size());
  md += "\n## Methods\n\n";
  for (const auto& m : kMethods) md += fmt::format("- `{}`: {}.\n", m[0], m[1]);
  md += "\nDepartures of preset `best` from the paper (`--preset no-<departure>` switches one off):\n\n";
  for (const auto& d : PaperDepartures())
    md += fmt::format("- `{}`{}: {} (paper: {}).\n", d.name, d.in_paper ? " (kept in preset `paper`)" : "", d.ours,
                      d.paper);
  md += fmt::format("\n## Measures\n\n{}\n## Figures\n", kMeasures);
  for (const auto& d : datasets)
    for (const auto& spec : d.experiments) {
      const PaperTable* t = FindPaperTable(spec.name);
      md += fmt::format("\n### {} on `{}`{}\n\n", spec.name, d.name, t ? " (paper " + t->caption + ")" : "");
      md += fmt::format("Modules at views {}{}; {}.\n\n", fmt::join(spec.module_views, ", "),
                        spec.jittered_training ? fmt::format(", trained on views jittered within {:g} degrees of "
                                                             "their own",
                                                             spec.view_band_deg)
                                               : std::string(),
                        spec.any_view ? std::string("each test action from one random azimuth")
                                      : fmt::format("test views {}", fmt::join(spec.test_views, ", ")));
      md += ExperimentTable(d, spec, entries);
    }
  return md;
}

}  // namespace grasptune
