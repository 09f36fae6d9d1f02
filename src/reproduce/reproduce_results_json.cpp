// results.json of `grasptune reproduce` (docs/data-format.md).
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "experiments/paper_results.h"
#include "experiments/presets.h"
#include "experiments/results_files.h"
#include "features/projection_kernel_choice.h"
#include "reproduce/reproduce_parts.h"
#include "reproduce/reproduce_robust.h"
#include "util/version.h"

namespace grasptune {
namespace {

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

nlohmann::json RunJson(const ReproduceRun& rr) {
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
  return j;
}

nlohmann::json SummaryJson(const ReproduceEntry& e) {
  std::vector<const MethodRun*> ptrs;
  for (const auto& rr : e.runs) ptrs.push_back(&rr.run);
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
  return summary;
}

}  // namespace

nlohmann::json ReproduceResultsJson(const ReproduceOptions& options, const ProtocolOptions& protocol,
                                    double seconds, const std::vector<ReproduceDataset>& datasets,
                                    const std::vector<ReproduceEntry>& entries) {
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
    for (const auto& rr : e.runs) runs.push_back(RunJson(rr));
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
                  {"summary", SummaryJson(e)}});
  }
  nlohmann::json departures = nlohmann::json::array();
  for (const auto& d : PaperDepartures())
    departures.push_back({{"name", d.name}, {"best", d.ours}, {"paper", d.paper}, {"in_paper", d.in_paper}});
  return {{"version", kVersion},   {"seed", options.seed},         {"seconds", seconds},
          {"repeats", options.repeats},  {"quick", options.quick},       {"split", protocol.split.ToString()},
          {"features", protocol.features}, {"components", protocol.components},
          {"kernel", ProjectionKernelName()},
          {"datasets", jd},        {"experiments", je},      {"paper_departures", departures},
          {"robust", RobustJson(entries)}};
}

}  // namespace grasptune
