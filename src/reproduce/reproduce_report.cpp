#include "reproduce/reproduce_report.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "features/projection_kernel_choice.h"
#include "reproduce/contact_sheet.h"
#include "reproduce/report_pictures.h"
#include "reproduce/reproduce_robust.h"
#include "experiments/paper_results.h"
#include "experiments/presets.h"
#include "util/atomic_file.h"
#include "util/image.h"
#include "util/version.h"

namespace grasptune {

std::string ComponentsText(int components) {
  if (components > 0) return std::to_string(components);
  return "each preset's: 50 in `best` and the methods on its features, the paper's 30 in `paper`";
}
namespace {

enum class Metric { kRms, kEsel, kEnorm, kMae, kActionClass };

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string RowLabel(const ExperimentSpec& spec, const std::string& cls, double view, bool all_views = false) {
  if (all_views) return fmt::format("{} any view", cls);
  return spec.classes.size() > 1 ? fmt::format("{} {:g}", cls, view) : fmt::format("{:g}", view);
}

// An entry's runs summarised per test set (class, view).
std::vector<SummaryRow> SummarizeEntry(const ReproduceEntry& e) {
  std::vector<const MethodRun*> runs;
  for (const auto& r : e.runs) runs.push_back(&r.run);
  return Summarize(runs);
}

Table MakeTable(const std::vector<ReproduceEntry>& entries, const std::string& dataset, const std::string& experiment,
                Metric metric) {
  Table t;
  std::vector<std::pair<std::string, double>> keys;
  const ExperimentSpec* spec = nullptr;
  for (const auto& e : entries) {
    if (e.dataset != dataset || e.spec.name != experiment || e.runs.empty()) continue;
    const std::vector<SummaryRow> summary = SummarizeEntry(e);
    if (!spec) {
      spec = &e.spec;
      t.header.push_back("method");
      for (const auto& s : summary) {
        keys.emplace_back(s.grasp_class, s.view);
        t.header.push_back(RowLabel(e.spec, s.grasp_class, s.view, s.all_views));
      }
    }
    if ((metric == Metric::kEsel || metric == Metric::kActionClass) && !e.runs.front().run.selects) continue;
    std::vector<std::string> row{e.method.Label()};
    for (const auto& s : summary) {
      switch (metric) {
        case Metric::kRms: row.push_back(fmt::format("{:.3f} ± {:.3f}", s.rms_mean, s.rms_sd)); break;
        case Metric::kEnorm: row.push_back(fmt::format("{:.1f} ± {:.1f}", s.enorm_mean, s.enorm_sd)); break;
        case Metric::kMae: row.push_back(fmt::format("{:.2f} ± {:.2f}", s.mae_mean, s.mae_sd)); break;
        case Metric::kActionClass:
          row.push_back(s.action_class_mean
                            ? fmt::format("{:.1f}% ± {:.1f}", *s.action_class_mean, *s.action_class_sd)
                            : "-");
          break;
        case Metric::kEsel:
          row.push_back(s.esel_mean ? fmt::format("{:.1f}% ± {:.1f}", *s.esel_mean, *s.esel_sd) : "-");
          break;
      }
    }
    t.rows.push_back(row);
  }
  if (!spec) return t;
  std::vector<std::string> paper{"paper"};
  bool any = false;
  for (const auto& [cls, view] : keys) {
    const PaperRow* p = FindPaperRow(experiment, cls, view);
    std::string cell = "-";
    if (p) {
      if (metric == Metric::kRms) cell = fmt::format("{:g}", p->rms);
      if (metric == Metric::kEnorm) cell = fmt::format("{:g} ± {:g} (per frame)", p->enorm_mean, p->enorm_std);
      if (metric == Metric::kEsel && p->esel_pct) cell = fmt::format("{:g}%", *p->esel_pct);
    }
    any = any || cell != "-";
    paper.push_back(cell);
  }
  if (any) t.rows.push_back(paper);
  return t;
}

// The RMS chart of one (data set, experiment): per test set, action-tuned
// (preset best) beside the baselines that do not tune to actions, and the
// paper's figure; whiskers one sd over repeats. None when no method ran.
std::optional<RgbImage> RmsChart(const std::vector<ReproduceEntry>& entries, const std::string& dataset,
                                 const std::string& experiment) {
  const std::vector<std::string> shown = {"action-tuned", "global-mdn", "ridge", "knn"};
  std::vector<std::string> groups;
  std::vector<std::pair<std::string, double>> keys;
  std::vector<ChartSeries> series;
  for (const std::string& method : shown)
    for (const auto& e : entries) {
      if (e.dataset != dataset || e.spec.name != experiment || e.runs.empty() ||
          !(e.method == MethodSpec{method, "best"}))
        continue;
      const std::vector<SummaryRow> summary = SummarizeEntry(e);
      if (groups.empty())
        for (const auto& row : summary) {
          groups.push_back(RowLabel(e.spec, row.grasp_class, row.view, row.all_views));
          keys.emplace_back(row.grasp_class, row.view);
        }
      if (summary.size() != groups.size()) continue;
      ChartSeries c{method, {}, {}};
      for (const auto& row : summary) {
        c.mean.push_back(row.rms_mean);
        c.sd.push_back(row.rms_sd);
      }
      series.push_back(std::move(c));
    }
  ChartSeries paper{"paper", {}, {}};
  bool any = false;
  for (const auto& [cls, view] : keys) {
    const PaperRow* p = FindPaperRow(experiment, cls, view);
    paper.mean.push_back(p ? std::optional<double>(p->rms) : std::nullopt);
    any = any || p;
  }
  if (any) series.push_back(std::move(paper));
  if (series.empty()) return std::nullopt;
  return GroupedBarChart(fmt::format("{} RMS ON {}", experiment, dataset), groups, series);
}

// Display width: the UTF-8 "±" counts as one column.
size_t Width(const std::string& s) {
  size_t w = 0;
  for (unsigned char c : s) w += (c & 0xC0) != 0x80;
  return w;
}

std::string PlainTable(const Table& t) {
  if (t.header.empty()) return "";
  std::vector<size_t> w(t.header.size(), 0);
  auto widen = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], Width(r[i]));
  };
  widen(t.header);
  for (const auto& r : t.rows) widen(r);
  auto line = [&](const std::vector<std::string>& r) {
    std::string s;
    for (size_t i = 0; i < r.size(); ++i) {
      const std::string pad(w[i] - Width(r[i]), ' ');
      s += i == 0 ? r[i] + pad : "  " + pad + r[i];
    }
    return s + "\n";
  };
  std::string s = line(t.header);
  for (const auto& r : t.rows) s += line(r);
  return s;
}

std::string MarkdownTable(const Table& t) {
  if (t.header.empty()) return "";
  std::string s = "| " + fmt::format("{}", fmt::join(t.header, " | ")) + " |\n|---|";
  for (size_t i = 1; i < t.header.size(); ++i) s += "---:|";
  s += "\n";
  for (const auto& r : t.rows) s += "| " + fmt::format("{}", fmt::join(r, " | ")) + " |\n";
  return s;
}

// Sample frames for the Table 4 sheet: per (class, view), three frames of the
// first test action (start of closing, two thirds, final grasp).
std::vector<SheetCell> SampleCells(const MethodRun& r, const Dataset& data) {
  std::vector<SheetCell> cells;
  const auto& preds = r.predictions;
  if (preds.size() != r.rows.size()) return cells;
  for (const auto& g : r.groups) {
    int action = -1, last = 0;
    for (const auto& p : preds)
      if (p.true_class == g.grasp_class && (g.all_views || SameView(p.true_view, g.view))) {
        if (action < 0) action = p.action;
        if (p.action == action) last = std::max(last, p.frame);
      }
    for (int want : {last / 3, 2 * last / 3, last})
      for (size_t k = 0; k < preds.size(); ++k) {
        const Prediction& p = preds[k];
        if (p.true_class != g.grasp_class || !(g.all_views || SameView(p.true_view, g.view)) || p.action != action ||
            p.frame != want)
          continue;
        SheetCell c;
        const size_t row = r.rows[k];
        c.input = GrayImage(data.width, data.height);
        std::copy_n(data.image(row), data.pixels_per_image(), c.input.pixels.data());
        c.estimate = p.estimate;
        c.view = {p.true_view, data.view_elevation_deg[row]};
        c.caption = fmt::format("{} {:g} E {:.1f}", p.true_class, p.true_view, (p.truth - p.estimate).norm());
        cells.push_back(std::move(c));
      }
  }
  return cells;
}

}  // namespace

std::string FormatSummaryTable(const std::vector<ReproduceEntry>& entries, const std::string& dataset,
                               const std::string& experiment) {
  const PaperTable* t = FindPaperTable(experiment);
  std::string s = fmt::format("{} on data set '{}'{}: RMS, mean ± sd over repeats\n", experiment, dataset,
                              t ? " (paper: " + t->caption + ")" : "");
  s += PlainTable(MakeTable(entries, dataset, experiment, Metric::kRms));
  const Table esel = MakeTable(entries, dataset, experiment, Metric::kEsel);
  if (esel.rows.size() > 0) {
    bool any = false;
    for (const auto& r : esel.rows)
      for (size_t i = 1; i < r.size(); ++i) any = any || r[i] != "-";
    if (any) s += "E_SEL, mean ± sd over repeats\n" + PlainTable(esel);
  }
  s += "Mean absolute angle error in degrees (16 angles), mean ± sd over repeats\n" +
       PlainTable(MakeTable(entries, dataset, experiment, Metric::kMae));
  return s;
}

std::vector<std::string> WriteReport(const ReportContext& ctx, const std::vector<ReproduceDataset>& datasets,
                                     const std::vector<ReproduceEntry>& entries) {
  std::vector<std::string> written;
  const HandModel hand =
      HandModel::Load(ctx.hand_path.empty() ? HandModel::DefaultPath() : std::filesystem::path(ctx.hand_path));
  std::string md = fmt::format(
      "# grasptune reproduction of the action-tuned architecture\n\n"
      "grasptune {}, seed {}, {} grid, {} repeats (independent action splits and training seeds), features `{}` "
      "(D = {}), projection kernel `{}`, total {:.1f} s.\n\n"
      "Every cell is the mean ± sample sd over the repeats of one figure per test set (class, view). "
      "RMS = sum ||t - t_hat||^2 / sum ||t - t_bar||^2 per test set (the paper's definition); E_SEL = % of frames "
      "whose own module did not give the lowest error (only for methods that select a module); E_NORM = ||t - "
      "t_hat|| in degrees over the 16 angles (mean over frames, then mean ± sd over repeats).\n\n"
      "**Only RMS and E_SEL compare with the paper.** The paper's E_NORM has no stated unit (it is the distance "
      "between 16 glove sensor readings), so our E_NORM in degrees is not comparable with it and is not claimed "
      "to be at or below it.\n\n"
      "Methods, all on the same split, PCA features and test frames of a repeat: `action-tuned` (the bank of "
      "modules, selection by the forward models' reconstruction error; preset `best` = grasptune's defaults, "
      "`paper` = the paper's configuration), `soft` (every module's candidate weighted by softmax(-err/T), T chosen "
      "on validation), `sequence` (the modules decoded over each whole test action by Viterbi: one class per action, "
      "a view that moves at most to a neighbouring module's between frames, its cost chosen on validation), "
      "`fallback` (action-tuned, but the pooled ridge estimate on frames where every module's error exceeds the "
      "largest on its own validation frames), `blend` (action-tuned, its candidate blended with that of the selected "
      "module's better-reconstructing neighbour in view, weights inverse to their errors), `peak` (action-tuned with "
      "Bishop's eq. 48 read-out: the kernel of largest prior / sigma^16), `oracle` (the candidate of the frame's own module: the bound of selection), `global-mdn` "
      "(one MDN on the pooled training frames, the same grid: no action tuning), `ridge` (one linear map on the "
      "pooled training frames, lambda chosen on validation), `knn` (k nearest training frames in feature space, k "
      "chosen on validation), `mean-pose` (the training mean).\n\n"
      "Departures of preset `best` from the paper (all switched off in preset `paper-strict`, all but the one "
      "marked in preset `paper`):\n\n",
      kVersion, ctx.seed, ctx.quick ? "quick (one point per network, short training)" : "full", ctx.repeats,
      ctx.features, ComponentsText(ctx.components), ProjectionKernelName(), ctx.seconds);
  for (const auto& d : PaperDepartures())
    md += fmt::format("- `{}`{}: {} (paper: {})\n", d.name, d.in_paper ? " (kept in preset `paper`)" : "", d.ours,
                      d.paper);
  md += "\n";
  for (const auto& d : datasets) {
    std::filesystem::create_directories(ctx.out / d.name);
    WritePng(ctx.out / d.name / "preview.png", MakeContactSheet(d.data, ContactSheetOptions{}));
    written.push_back(d.name + "/preview.png");
    md += fmt::format("# Data set `{}`\n\n{}.\n\n![data set {}]({}/preview.png)\n\n", d.name, d.note, d.name, d.name);
    RenderOptions ro;
    ro.width = d.data.width;
    ro.height = d.data.height;
    for (const auto& spec : d.experiments) {
      const PaperTable* t = FindPaperTable(spec.name);
      md += fmt::format("## {} on `{}`{}\n\n", spec.name, d.name, t ? " (paper " + t->caption + ")" : "");
      md += fmt::format("Modules at views {}{}; {}.\n\n", fmt::join(spec.module_views, ", "),
                        spec.jittered_training
                            ? fmt::format(", each trained on its actions seen from views jittered within +-{:g} "
                                          "degrees of its own (every method on the same frames)",
                                          spec.view_band_deg)
                            : std::string(),
                        spec.any_view ? std::string("test frames: each test action seen from one azimuth drawn "
                                                    "uniformly between the extreme views, none within 2.5 degrees "
                                                    "of a module's view")
                                      : fmt::format("test views {}", fmt::join(spec.test_views, ", ")));
      md += "RMS (mean ± sd over repeats):\n\n" + MarkdownTable(MakeTable(entries, d.name, spec.name, Metric::kRms));
      if (const std::optional<RgbImage> chart = RmsChart(entries, d.name, spec.name)) {
        const std::string rel = fmt::format("{}/{}/rms.png", d.name, spec.name);
        std::filesystem::create_directories((ctx.out / rel).parent_path());
        WritePng(ctx.out / rel, *chart);
        written.push_back(rel);
        md += fmt::format("\n![RMS per test set: action-tuned beside the baselines and the paper, whiskers one sd "
                          "over repeats]({})\n",
                          rel);
      }
      if (spec.esel_applies)
        md += "\nE_SEL (mean ± sd over repeats):\n\n" +
              MarkdownTable(MakeTable(entries, d.name, spec.name, Metric::kEsel));
      md += "\nPer-action class accuracy (% of test actions whose frames select the true class in the majority; "
            "methods that select a module; mean ± sd over repeats):\n\n" +
            MarkdownTable(MakeTable(entries, d.name, spec.name, Metric::kActionClass));
      md += "\nMean absolute error per angle in degrees (over frames and the 16 angles; mean ± sd over "
            "repeats; the paper gives no such figure):\n\n" +
            MarkdownTable(MakeTable(entries, d.name, spec.name, Metric::kMae));
      md += "\nE_NORM in degrees (mean over frames; mean ± sd over repeats; the paper's column has no stated "
            "unit and is not comparable):\n\n" +
            MarkdownTable(MakeTable(entries, d.name, spec.name, Metric::kEnorm));
      for (const auto& e : entries) {
        if (e.dataset != d.name || e.spec.name != spec.name || !(e.method == MethodSpec{"action-tuned", "best"}))
          continue;
        if (e.runs.empty()) continue;
        std::vector<SheetCell> cells = SampleCells(e.runs.front().run, spec.any_view ? d.any_view : d.data);
        if (cells.empty()) continue;
        const std::string rel = fmt::format("{}/{}/samples.png", d.name, spec.name);
        std::filesystem::create_directories((ctx.out / rel).parent_path());
        WritePng(ctx.out / rel, PoseSheet(hand, ro, cells, 3));
        written.push_back(rel);
        md += fmt::format("\nSample test frames of action-tuned, repeat 0 (as the paper's Table 4): input | "
                          "estimated pose rendered from the same view | E_NORM in degrees.\n\n![samples]({})\n",
                          rel);
      }
      md += "\n<details><summary>What each method chose, repeat 0</summary>\n\n";
      for (const auto& e : entries) {
        if (e.dataset != d.name || e.spec.name != spec.name || e.runs.empty()) continue;
        for (const auto& line : e.runs.front().run.notes) md += fmt::format("- {}: {}\n", e.method.Label(), line);
      }
      md += "\n</details>\n\n";
    }
  }
  md += RobustReport(ctx.out, entries, &written);
  WriteFileAtomic(ctx.out / "report.md", md);
  written.push_back("report.md");
  return written;
}

}  // namespace grasptune
