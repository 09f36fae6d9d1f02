#include "cli/reproduce_report.h"

#include <fmt/format.h>

#include "cli/contact_sheet.h"
#include "cli/report_pictures.h"
#include "experiments/paper_results.h"
#include "experiments/results_files.h"
#include "util/atomic_file.h"
#include "util/image.h"
#include "util/version.h"

namespace grasptune {
namespace {

std::string GroupLabel(const ExperimentResult& r, const GroupMetrics& g) {
  return r.spec.classes.size() > 1 ? fmt::format("{} {:g}", g.grasp_class, g.view) : fmt::format("{:g}", g.view);
}

// Sample frames for the Table 4 sheet: per (class, view), three frames of the
// first test action (start of closing, two thirds, final grasp).
std::vector<SheetCell> SampleCells(const ExperimentResult& r, const Dataset& data) {
  std::vector<SheetCell> cells;
  const auto& preds = r.eval.predictions;
  for (const auto& g : r.eval.groups) {
    int action = -1, last = 0;
    for (const auto& p : preds)
      if (p.true_class == g.grasp_class && SameView(p.true_view, g.view)) {
        if (action < 0) action = p.action;
        if (p.action == action) last = std::max(last, p.frame);
      }
    for (int want : {last / 3, 2 * last / 3, last})
      for (size_t k = 0; k < preds.size(); ++k) {
        const Prediction& p = preds[k];
        if (p.true_class != g.grasp_class || !SameView(p.true_view, g.view) || p.action != action || p.frame != want)
          continue;
        SheetCell c;
        const size_t row = r.eval.rows[k];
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

std::vector<std::string> WriteReport(const ReportContext& ctx, const std::vector<ExperimentResult>& results) {
  std::vector<std::string> written;
  const HandModel hand = HandModel::Load(ctx.hand_path.empty() ? HandModel::DefaultPath() : std::filesystem::path(ctx.hand_path));
  RenderOptions ro;
  ro.width = ctx.data->width;
  ro.height = ctx.data->height;
  std::string md = fmt::format(
      "# grasptune reproduction of the action-tuned architecture\n\n"
      "grasptune {}, seed {}, {} grid, total {:.1f} s. {}\n\n"
      "Our figures beside the paper's (Tables 3, 5, 6). RMS = sum ||t - t_hat||^2 / sum ||t - t_bar||^2 per test "
      "set; E_NORM in degrees over all 16 angles (mean +- population std); E_SEL = % of frames whose own module "
      "did not give the lowest error.\n\n",
      kVersion, ctx.seed, ctx.quick ? "quick (one point per network)" : "full", ctx.seconds, ctx.dataset_note);
  // The data set itself, as `grasptune preview` draws it.
  WritePng(ctx.out / "dataset_preview.png", MakeContactSheet(*ctx.data, ContactSheetOptions{}));
  written.push_back("dataset_preview.png");
  md += "Sample frames of the data set (rows: class and action; column groups: viewpoints; frames "
        "left to right):\n\n![data set](dataset_preview.png)\n\n";
  for (const auto& r : results) {
    const std::string name = r.spec.name;
    std::filesystem::create_directories(ctx.out / name);
    WritePredictionsCsv(ctx.out / name / "predictions.csv", r.eval.predictions);
    written.push_back(name + "/predictions.csv");
    const PaperTable* t = FindPaperTable(name);
    md += fmt::format("## {}{}\n\n", name, t ? " (paper " + t->caption + ")" : "");
    md += fmt::format("Modules: {}; test views: {}. Training {:.1f} s.\n\n", r.module_reports.size(),
                      fmt::join(r.spec.test_views, ", "), r.build.seconds);
    md += FormatComparisonMarkdown(name, r.eval.groups) + "\n";

    std::vector<BarGroup> rms, esel;
    for (const auto& g : r.eval.groups) {
      const PaperRow* p = FindPaperRow(name, g.grasp_class, g.view);
      rms.push_back({GroupLabel(r, g), g.rms, p ? std::optional<double>(p->rms) : std::nullopt});
      esel.push_back({GroupLabel(r, g), g.esel_pct, p ? p->esel_pct : std::nullopt});
    }
    WritePng(ctx.out / name / "rms.png", BarChart(name + " RMS BY VIEW", rms));
    written.push_back(name + "/rms.png");
    md += fmt::format("![RMS by viewpoint]({}/rms.png)\n", name);
    if (r.spec.esel_applies) {
      WritePng(ctx.out / name / "esel.png", BarChart(name + " E_SEL % BY VIEW", esel));
      written.push_back(name + "/esel.png");
      md += fmt::format("![E_SEL by viewpoint]({}/esel.png)\n", name);
    }
    std::vector<SheetCell> cells = SampleCells(r, *ctx.data);
    if (!cells.empty()) {
      WritePng(ctx.out / name / "samples.png", PoseSheet(hand, ro, cells, 3));
      written.push_back(name + "/samples.png");
      md += fmt::format("\nSample test frames (as the paper's Table 4): input | estimated pose rendered from the "
                        "same view | E_NORM in degrees.\n\n![samples]({}/samples.png)\n",
                        name);
    }
    md += "\n<details><summary>Model selection per module</summary>\n\n";
    for (const auto& line : r.module_reports) md += "- " + line + "\n";
    md += "\n</details>\n\nSelection confusion (rows: true class@view, columns: selected):\n\n";
    const ConfusionMatrix& c = r.eval.confusion;
    md += "| true \\ selected | " + fmt::format("{}", fmt::join(c.selected_labels, " | ")) + " |\n|---|";
    for (size_t k = 0; k < c.selected_labels.size(); ++k) md += "---:|";
    md += "\n";
    for (size_t i = 0; i < c.true_labels.size(); ++i)
      md += "| " + c.true_labels[i] + " | " + fmt::format("{}", fmt::join(c.counts[i], " | ")) + " |\n";
    md += "\n";
  }
  WriteFileAtomic(ctx.out / "report.md", md);
  written.push_back("report.md");
  return written;
}

}  // namespace grasptune
