#include "bank/bank_description.h"

#include <cmath>

#include <fmt/format.h>

#include "bank/bank_training.h"
#include "util/json_text.h"
#include "util/version.h"

namespace grasptune {
namespace {

nlohmann::json Grid(const std::vector<GridResult>& grid, bool kernels) {
  nlohmann::json out = nlohmann::json::array();
  for (const GridResult& g : grid) {
    nlohmann::json j = {{"hidden", g.hidden},
                        {"validation_score", g.validation_score},
                        {"iterations", g.iterations},
                        {"seconds", g.seconds}};
    if (kernels) j["kernels"] = g.kernels;
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json Summary(const TrainingSummary& s) {
  // JSON has no NaN: a loss without validation is null.
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"optimizer", s.optimizer},
          {"termination", TerminationToString(s.termination)},
          {"iterations", s.iterations},
          {"initial_loss", number(s.initial_loss)},
          {"final_loss", number(s.final_loss)},
          {"best_validation_loss", number(s.best_validation_loss)},
          {"best_iteration", s.best_iteration},
          {"seconds", s.seconds},
          {"seed", s.seed},
          {"restarts", s.restarts},
          {"best_restart", s.best_restart}};
}

}  // namespace

nlohmann::json DescribeBank(const ModuleBank& bank) {
  nlohmann::json modules = nlohmann::json::array();
  for (const Module& m : bank.modules()) {
    const ModuleSelection& s = m.selection;
    modules.push_back({{"label", m.key.Label()},
                       {"grasp_class", m.key.grasp_class},
                       {"azimuth_deg", m.key.azimuth_deg},
                       {"elevation_deg", m.key.elevation_deg},
                       {"skip", m.skip.empty() ? nlohmann::json(nullptr)
                                               : nlohmann::json{{"lambda", m.skip.lambda},
                                                                {"factor", std::isinf(m.skip.factor)
                                                                               ? nlohmann::json("inf")
                                                                               : nlohmann::json(m.skip.factor)},
                                                                {"validation_mse", m.skip.validation_mse}}},
                       {"mdn", {{"hidden", m.inverse.hidden()},
                                {"kernels", m.inverse.kernels()},
                                {"grid", Grid(s.mdn_grid, true)},
                                {"choice", s.mdn_choice},
                                {"summary", Summary(s.mdn_summary)}}},
                       {"forward", {{"layers", m.forward.layer_sizes()},
                                    {"grid", Grid(s.mlp_grid, false)},
                                    {"choice", s.mlp_choice},
                                    {"summary", Summary(s.mlp_summary)}}},
                       {"train_frames", s.train_frames},
                       {"validation_frames", s.validation_frames}});
  }
  const FeatureExtractor& fe = bank.extractor();
  return {{"grasptune_version", kVersion},
          {"features", {{"name", fe.name()}, {"inputs", fe.input_dim()}, {"components", fe.output_dim()}}},
          {"normalization", bank.normalizer().ToJson()},
          {"modules", modules},
          {"info", bank.info()}};
}

std::string DescribeBankText(const ModuleBank& bank, const std::string& source) {
  const nlohmann::json& info = bank.info();
  const FeatureExtractor& fe = bank.extractor();
  std::string out = fmt::format("model {}\n", source);
  out += fmt::format("  features: {}, {} components of {} pixels", fe.name(), fe.output_dim(), fe.input_dim());
  if (info.contains("image_width") && info.contains("image_height"))
    out += fmt::format(" ({}x{} images)", DumpJson(info["image_width"]), DumpJson(info["image_height"]));
  out += '\n';
  out += bank.normalizer().enabled()
             ? "  normalisation: hand framed and gray levels matched before features (frames of any size)\n"
             : "  normalisation: none (raw frames of the training size)\n";
  if (info.contains("split")) {
    const nlohmann::json& split = info["split"];
    out += fmt::format("  split: {} actions per class for training/validation/test (seed {})\n", split.value("split", std::string("?")),
                       DumpJson(split.value("seed", nlohmann::json())));
    for (const char* part : {"train", "validation", "test"})
      if (split.contains(part)) out += fmt::format("    {} actions: {}\n", part, DumpJson(split[part]));
  }
  if (info.contains("seed")) out += fmt::format("  seed: {}\n", DumpJson(info["seed"]));
  // The options that shape a model most, in one line each; `info --json`
  // has every one.
  auto field = [](const nlohmann::json& j, const char* key) {
    if (!j.is_object() || !j.contains(key)) return std::string("?");
    return j[key].is_string() ? j[key].get<std::string>() : DumpJson(j[key]);
  };
  if (info.contains("train_options")) {
    const nlohmann::json& t = info["train_options"];
    out += fmt::format("  training: MDN H {} x K {} ({}, up to {} iterations), forward L {}, MDN chosen by {}\n",
                       field(t, "mdn_hidden"), field(t, "mdn_kernels"),
                       t.contains("mdn") ? field(t["mdn"], "optimizer") : "?",
                       t.contains("mdn") ? field(t["mdn"], "max_iterations") : "?", field(t, "mlp_hidden"),
                       t.value("select_mdn_by_estimate", true) ? "validation error of the estimate"
                                                               : "validation likelihood");
  }
  if (info.contains("dataset")) {
    const nlohmann::json& d = info["dataset"];
    const nlohmann::json g = d.value("generator_options", nlohmann::json());
    out += fmt::format("  data set: {} (seed {}, grasptune {})\n", field(d, "source"), field(d, "seed"),
                       field(d, "version"));
    out += fmt::format("    {} data set, classes {}, azimuths {}, elevations {}, {} actions x {} frames\n",
                       field(g, "dataset"), field(g, "classes"), field(g, "azimuths_deg"), field(g, "elevations_deg"),
                       field(g, "actions"), field(g, "frames"));
  }
  out += fmt::format("  {} modules:\n", bank.num_modules());
  for (const Module& m : bank.modules()) {
    out += fmt::format("    {}\n", ModuleReport(m));
    const ModuleSelection& s = m.selection;
    std::string grid;
    for (size_t g = 0; g < s.mdn_grid.size(); ++g)
      grid += fmt::format("{}H={} K={}: {:.4g}{}", g ? ", " : "", s.mdn_grid[g].hidden, s.mdn_grid[g].kernels,
                          s.mdn_grid[g].validation_score, int(g) == s.mdn_choice ? " (kept)" : "");
    out += fmt::format("      MDN grid: {}\n", grid);
    grid.clear();
    for (size_t g = 0; g < s.mlp_grid.size(); ++g)
      grid += fmt::format("{}L={}: {:.4g}{}", g ? ", " : "", s.mlp_grid[g].hidden, s.mlp_grid[g].validation_score,
                          int(g) == s.mlp_choice ? " (kept)" : "");
    out += fmt::format("      forward grid: {}\n", grid);
    out += fmt::format("      MDN training: {}\n      forward training: {}\n", s.mdn_summary.BriefReport(),
                       s.mlp_summary.BriefReport());
  }
  return out;
}

}  // namespace grasptune
