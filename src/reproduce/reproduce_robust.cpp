#include "reproduce/reproduce_robust.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reproduce/report_pictures.h"
#include "experiments/perturbation.h"
#include "util/image.h"

namespace grasptune {
namespace {

bool Perturbed(const ReproduceRun& r) { return r.run.perturbed.size() == RobustPerturbations().size(); }

bool HasPerturbed(const ReproduceEntry& e) { return std::any_of(e.runs.begin(), e.runs.end(), Perturbed); }

// The entry's runs that have perturbed metrics, with the groups of
// perturbation k (k < 0: unperturbed), summarised.
std::vector<SummaryRow> SummaryOf(const ReproduceEntry& e, int k) {
  std::vector<MethodRun> runs;
  for (const auto& r : e.runs) {
    if (!Perturbed(r)) continue;
    MethodRun m;
    m.groups = k < 0 ? r.run.groups : r.run.perturbed[size_t(k)].groups;
    runs.push_back(std::move(m));
  }
  std::vector<const MethodRun*> ptrs;
  for (const auto& m : runs) ptrs.push_back(&m);
  return Summarize(ptrs);
}

nlohmann::json RobustOrNull(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json RobustFinite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double MeanRms(const std::vector<SummaryRow>& rows) {
  double s = 0;
  for (const auto& r : rows) s += r.rms_mean;
  return s / double(rows.size());
}

}  // namespace

bool RobustApplies(const std::string& dataset, const std::string& experiment) {
  return dataset == "paper" && (experiment == "DA-TEST" || experiment == "DV-TEST-1");
}

nlohmann::json RobustJson(const std::vector<ReproduceEntry>& entries) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : entries) {
    if (!HasPerturbed(e)) continue;
    const std::vector<SummaryRow> base = SummaryOf(e, -1);
    nlohmann::json unperturbed = nlohmann::json::array();
    for (const auto& s : base)
      unperturbed.push_back({{"class", s.grasp_class}, {"view", s.view}, {"rms_mean", RobustFinite(s.rms_mean)},
                             {"esel_pct_mean", RobustOrNull(s.esel_mean)}});
    nlohmann::json perturbations = nlohmann::json::array();
    for (size_t k = 0; k < RobustPerturbations().size(); ++k) {
      const std::vector<SummaryRow> rows = SummaryOf(e, int(k));
      nlohmann::json jr = nlohmann::json::array();
      for (size_t g = 0; g < rows.size() && g < base.size(); ++g) {
        const SummaryRow& s = rows[g];
        const SummaryRow& b = base[g];
        jr.push_back({{"class", s.grasp_class},
                      {"view", s.view},
                      {"rms_mean", RobustFinite(s.rms_mean)},
                      {"rms_ratio", RobustFinite(s.rms_mean / b.rms_mean)},
                      {"esel_pct_mean", RobustOrNull(s.esel_mean)},
                      {"esel_pct_change", s.esel_mean && b.esel_mean ? nlohmann::json(*s.esel_mean - *b.esel_mean)
                                                                     : nlohmann::json(nullptr)}});
      }
      perturbations.push_back({{"perturbation", RobustPerturbations()[k].name}, {"rows", jr}});
    }
    nlohmann::json repeats = nlohmann::json::array();
    for (const auto& r : e.runs)
      if (Perturbed(r)) repeats.push_back(r.run.repeat);
    out.push_back({{"dataset", e.dataset},
                   {"experiment", e.spec.name},
                   {"repeats", repeats},
                   {"method", e.method.method},
                   {"preset", e.method.preset},
                   {"unperturbed", unperturbed},
                   {"perturbations", perturbations}});
  }
  return out;
}

std::string RobustReport(const std::filesystem::path& out, const std::vector<ReproduceEntry>& entries,
                         std::vector<std::string>* written) {
  std::vector<std::pair<std::string, std::string>> sets;  // (data set, experiment)
  for (const auto& e : entries)
    if (HasPerturbed(e) && std::find(sets.begin(), sets.end(), std::pair{e.dataset, e.spec.name}) == sets.end())
      sets.emplace_back(e.dataset, e.spec.name);
  if (sets.empty()) return "";
  const auto& perturbations = RobustPerturbations();
  std::string md =
      "# ROBUST: test frames perturbed as a camera would\n\n"
      "The test frames of repeat 0, shifted (black comes in), scaled about the frame centre (bilinear), with "
      "another gain or gamma on gray levels v/255, the background level 0 lifted to 30, Gaussian noise (SD 8 "
      "levels) or a 3x3 box blur, estimated by the methods fitted on the unperturbed training frames (nothing is "
      "retrained). Per method: RMS (mean over the experiment's test sets) per "
      "perturbation, beside the same repeat's unperturbed figures. For action-tuned (best), the worst test set's RMS ratio to its unperturbed RMS and the worst "
      "rise of E_SEL in points (issue 28's acceptance: at most 1.2x and 3 points).\n\n";
  for (const auto& [dataset, experiment] : sets) {
    std::vector<const ReproduceEntry*> shown;
    for (const auto& e : entries)
      if (e.dataset == dataset && e.spec.name == experiment && HasPerturbed(e)) shown.push_back(&e);
    md += fmt::format("## ROBUST {} on `{}`\n\n", experiment, dataset);
    std::string header = "| perturbation |", rule = "|---|";
    for (const auto* e : shown) {
      header += fmt::format(" {} |", e->method.Label());
      rule += "---:|";
    }
    const ReproduceEntry* best = nullptr;
    for (const auto* e : shown)
      if (e->method == MethodSpec{"action-tuned", "best"}) best = e;
    if (best) {
      header += " worst RMS ratio (best) | worst E_SEL change (best) |";
      rule += "---:|---:|";
    }
    md += header + "\n" + rule + "\n";
    // Short group labels for the chart (the bitmap font's width).
    const std::vector<std::string> short_names = {"X3",  "X6",   "Y3",   "Y6",    "S0.9",  "S0.95", "S1.1",
                                                  "G0.8", "G1.2", "GM0.7", "GM1.5", "BG30", "N8",    "BLUR"};
    std::vector<std::string> groups{"NONE"};
    std::vector<ChartSeries> series;
    for (const auto* e : shown)
      series.push_back({e->method.preset == "best" ? e->method.method : e->method.method + " " + e->method.preset, {}, {}});
    const std::vector<SummaryRow> best_base = best ? SummaryOf(*best, -1) : std::vector<SummaryRow>{};
    for (int k = -1; k < int(perturbations.size()); ++k) {
      if (k >= 0)
        groups.push_back(size_t(k) < short_names.size() ? short_names[size_t(k)] : perturbations[size_t(k)].name);
      std::string line = fmt::format("| {} |", k < 0 ? "none (as rendered)" : perturbations[size_t(k)].name);
      for (size_t m = 0; m < shown.size(); ++m) {
        const double rms = MeanRms(SummaryOf(*shown[m], k));
        line += fmt::format(" {:.3f} |", rms);
        series[m].mean.push_back(std::isfinite(rms) ? std::optional<double>(rms) : std::nullopt);
        series[m].sd.push_back(std::nullopt);
      }
      if (best) {
        const std::vector<SummaryRow> rows = SummaryOf(*best, k);
        double worst_ratio = 0;
        std::optional<double> worst_esel;
        for (size_t g = 0; g < rows.size() && g < best_base.size(); ++g) {
          worst_ratio = std::max(worst_ratio, rows[g].rms_mean / best_base[g].rms_mean);
          if (rows[g].esel_mean && best_base[g].esel_mean) {
            const double d = *rows[g].esel_mean - *best_base[g].esel_mean;
            worst_esel = worst_esel ? std::max(*worst_esel, d) : d;
          }
        }
        line += fmt::format(" {:.2f} | {} |", worst_ratio, worst_esel ? fmt::format("{:+.1f}", *worst_esel) : "-");
      }
      md += line + "\n";
    }
    // The chart: action-tuned (best and paper) and the baselines that do not tune to actions.
    std::vector<ChartSeries> drawn;
    for (auto& s : series)
      if (s.name == "action-tuned" || s.name == "action-tuned paper" || s.name == "ridge" || s.name == "knn" ||
          s.name == "global-mdn")
        drawn.push_back(std::move(s));
    if (!drawn.empty()) {
      const std::string rel = fmt::format("{}/{}/robust.png", dataset, experiment);
      std::filesystem::create_directories((out / rel).parent_path());
      WritePng(out / rel, GroupedBarChart(fmt::format("ROBUST {} RMS ON {}", experiment, dataset), groups, drawn));
      written->push_back(rel);
      md += fmt::format(
          "\n![ROBUST: RMS per perturbation, mean over test sets]({})\n\nChart labels: X3/X6 and Y3/Y6 shifts, S "
          "scale, G gain, GM gamma, BG30 background, N8 noise, BLUR 3x3 blur.\n",
          rel);
    }
    md += "\n";
  }
  return md;
}

}  // namespace grasptune
