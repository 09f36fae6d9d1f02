#include "experiments/results_files.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "experiments/bank_builder.h"
#include "experiments/paper_results.h"
#include "features/projection_kernel_choice.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/version.h"

namespace grasptune {
namespace {

std::string Pct(const std::optional<double>& v) { return v ? fmt::format("{:.1f}%", *v) : "-"; }
std::string PaperPct(const PaperRow* p) { return p && p->esel_pct ? fmt::format("{:g}%", *p->esel_pct) : "-"; }

struct Cells {
  std::string label, frames, rms, rms_paper, mae, enorm, enorm_paper, esel, esel_paper;
};

std::vector<Cells> MakeCells(const std::string& experiment, const std::vector<GroupMetrics>& rows) {
  std::vector<Cells> out;
  for (const auto& g : rows) {
    const PaperRow* p = FindPaperRow(experiment, g.grasp_class, g.view);
    out.push_back({fmt::format("{} {:g} deg", g.grasp_class, g.view), std::to_string(g.frames),
                   fmt::format("{:.3f}", g.rms), p ? fmt::format("{:.2f}", p->rms) : "-",
                   fmt::format("{:.2f}", g.mae_deg), fmt::format("{:.1f} +- {:.1f}", g.enorm_mean, g.enorm_std),
                   p ? fmt::format("{:g} +- {:g}", p->enorm_mean, p->enorm_std) : "-", Pct(g.esel_pct), PaperPct(p)});
  }
  return out;
}

nlohmann::json OrNull(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string FormatComparisonTable(const std::string& experiment, const std::vector<GroupMetrics>& rows) {
  const PaperTable* t = FindPaperTable(experiment);
  std::string s = fmt::format("{}{}\n", experiment, t ? " (paper: " + t->caption + ")" : "");
  s += fmt::format("{:<12} {:>6}  {:>7} {:>6}  {:>9}  {:>15} {:>13}  {:>7} {:>6}\n", "class/view", "frames", "RMS",
                   "paper", "MAE (deg)", "E_NORM (deg)", "paper", "E_SEL", "paper");
  for (const auto& c : MakeCells(experiment, rows))
    s += fmt::format("{:<12} {:>6}  {:>7} {:>6}  {:>9}  {:>15} {:>13}  {:>7} {:>6}\n", c.label, c.frames, c.rms,
                     c.rms_paper, c.mae, c.enorm, c.enorm_paper, c.esel, c.esel_paper);
  return s;
}

std::string FormatComparisonMarkdown(const std::string& experiment, const std::vector<GroupMetrics>& rows) {
  std::string s =
      "| class / view | frames | RMS ours | RMS paper | MAE ours (deg) | E_NORM ours (deg) | E_NORM paper | E_SEL ours "
      "| E_SEL paper |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : MakeCells(experiment, rows))
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", c.label, c.frames, c.rms, c.rms_paper,
                     c.mae, c.enorm,
                     c.enorm_paper, c.esel, c.esel_paper);
  return s;
}

nlohmann::json GroupToJson(const std::string& experiment, const GroupMetrics& g) {
  nlohmann::json joints = nlohmann::json::object();
  for (int j = 0; j < kNumAngles; ++j) joints[std::string(AngleNames()[j])] = g.joint_rmse[j];
  nlohmann::json row = {{"class", g.grasp_class},     {"view", g.view},
                        {"frames", g.frames},         {"rms", Finite(g.rms)},
                        {"enorm_mean", g.enorm_mean}, {"enorm_std", g.enorm_std},
                        {"mae_deg", g.mae_deg},       {"esel_pct", OrNull(g.esel_pct)},
                        {"joint_rmse", joints}};
  const PaperRow* p = FindPaperRow(experiment, g.grasp_class, g.view);
  row["paper"] = p ? nlohmann::json{{"rms", p->rms},
                                    {"enorm_mean", p->enorm_mean},
                                    {"enorm_std", p->enorm_std},
                                    {"esel_pct", OrNull(p->esel_pct)}}
                   : nlohmann::json(nullptr);
  return row;
}

nlohmann::json ConfusionToJson(const ConfusionMatrix& c) {
  return {{"true", c.true_labels}, {"selected", c.selected_labels}, {"counts", c.counts}};
}

void WritePredictionsCsv(const std::filesystem::path& path, const std::vector<Prediction>& predictions) {
  std::string s = "action,frame,class,view,selected_class,selected_view";
  for (const char* prefix : {"true_", "est_"})
    for (auto name : AngleNames()) s += fmt::format(",{}{}", prefix, name);
  s += '\n';
  for (const auto& p : predictions) {
    // A method that selects no module leaves selected_class and selected_view empty.
    s += fmt::format("{},{},{},{:g},{},{}", p.action, p.frame, p.true_class, p.true_view, p.selected_class,
                     p.selected_class.empty() ? std::string() : fmt::format("{:g}", p.selected_view));
    for (int j = 0; j < kNumAngles; ++j) s += fmt::format(",{:.9g}", p.truth[j]);
    for (int j = 0; j < kNumAngles; ++j) s += fmt::format(",{:.9g}", p.estimate[j]);
    s += '\n';
  }
  CheckWritable(path, "predictions file");
  WriteFileAtomic(path, s);
}

std::vector<Prediction> ReadPredictionsCsv(const std::filesystem::path& path) {
  std::istringstream in(ReadFile(path, "predictions file"));
  std::string line;
  if (!std::getline(in, line) || line.rfind("action,frame,class,view,selected_class,selected_view", 0) != 0)
    Fail("'{}' is not a grasptune predictions CSV (bad header)", path.string());
  std::vector<Prediction> out;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 6 + 2 * kNumAngles)
      Fail("'{}' line {}: {} fields, expected {}", path.string(), lineno, f.size(), 6 + 2 * kNumAngles);
    try {
      Prediction p;
      p.action = std::stoi(f[0]);
      p.frame = std::stoi(f[1]);
      p.true_class = f[2];
      p.true_view = std::stod(f[3]);
      p.selected_class = f[4];
      if (p.selected_class.empty() != f[5].empty()) throw std::invalid_argument("selection");
      p.selected_view = f[5].empty() ? 0 : std::stod(f[5]);
      for (int j = 0; j < kNumAngles; ++j) {
        p.truth[j] = std::stod(f[6 + j]);
        p.estimate[j] = std::stod(f[6 + kNumAngles + j]);
      }
      out.push_back(std::move(p));
    } catch (const std::exception&) {
      Fail("'{}' line {}: a field is not a number (or only one of selected_class, selected_view is empty)",
           path.string(), lineno);
    }
  }
  return out;
}

nlohmann::json EvaluationToJson(const Evaluation& ev, const std::string& model, const std::string& data,
                                const std::string& experiment, double soft_temperature) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& g : ev.groups) rows.push_back(GroupToJson(experiment, g));
  return {{"version", kVersion},
          {"kernel", ProjectionKernelName()},
          {"model", model},
          {"data", data},
          {"rows", rows},
          {"confusion", ConfusionToJson(ev.confusion)},
          {"soft_temperature", soft_temperature > 0 ? nlohmann::json(soft_temperature) : nlohmann::json(nullptr)}};
}

}  // namespace grasptune
