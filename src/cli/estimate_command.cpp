// grasptune estimate: joint angles, grasp class and viewpoint of new images.
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bank/module_bank.h"
#include "bank/sequence_decoding.h"
#include "bank/uncertainty.h"
#include "cli/cli.h"
#include "cli/report_pictures.h"
#include "dataset/dataset.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/image.h"
#include "util/json_text.h"
#include "util/version.h"

namespace grasptune {
namespace {

struct EstimateArgs {
  std::string model, csv, json, render, hand;
  std::vector<std::string> inputs;
  double soft = 0;
  int threads = 0, columns = 4;
  bool mixture = false;
  bool sequence = false;
  double sequence_view_cost = 4;
};

struct Inputs {
  std::vector<std::string> names;
  std::vector<uint8_t> pixels;
  int width = 0, height = 0;
};

bool IsHdf5(const std::string& path) {
  return path.size() > 3 && (path.ends_with(".h5") || path.ends_with(".hdf5"));
}

void CheckSize(const std::string& name, int w, int h, int want_w, int want_h) {
  if (w != want_w || h != want_h)
    Fail("input '{}' is {}x{}, the model was trained on {}x{} images (a data set must match; a PNG is fitted)", name,
         w, h, want_w, want_h);
}

Inputs ReadInputs(const std::vector<std::string>& paths, int want_w, int want_h) {
  Inputs in{{}, {}, want_w, want_h};
  for (const auto& path : paths) {
    if (IsHdf5(path)) {
      Dataset d = ReadDataset(path);
      CheckSize(path, d.width, d.height, want_w, want_h);
      for (size_t i = 0; i < d.size(); ++i) in.names.push_back(fmt::format("{}[{}]", path, i));
      in.pixels.insert(in.pixels.end(), d.images.begin(), d.images.end());
    } else {
      // Any PNG: to 8-bit gray, then fitted to the model's size keeping the
      // aspect ratio, padded with the renderer's black (util/image.h).
      const GrayImage g = FitImage(ReadPngGray(path), want_w, want_h, 0);
      in.names.push_back(path);
      in.pixels.insert(in.pixels.end(), g.pixels.begin(), g.pixels.end());
    }
  }
  return in;
}

void RunEstimate(const EstimateArgs& a) {
  if (a.mixture && a.json.empty()) Fail("--mixture: the mixture is written into --json, which is not given");
  for (const auto& [path, what] : {std::pair{a.csv, "CSV output"}, {a.json, "JSON output"}, {a.render, "render output"}})
    if (!path.empty()) CheckWritable(path, what);
  ModuleBank bank = ModuleBank::Load(a.model);
  const int w = bank.info().value("image_width", 98), h = bank.info().value("image_height", 135);
  if (w * h != bank.pixels()) Fail("model '{}' records {}x{} images but its extractor reads {} pixels", a.model, w, h, bank.pixels());
  Inputs in = ReadInputs(a.inputs, w, h);
  EstimateOptions options;
  options.threads = a.threads;
  if (a.soft > 0) {
    options.soft_combination = true;
    options.temperature = a.soft;
  }
  Estimates e = bank.Estimate(in.pixels.data(), in.names.size(), options);
  std::optional<SequenceDecoding> decoded;
  if (a.sequence) {
    if (a.soft > 0) Fail("--sequence and --soft: choose one way of combining the modules");
    SequenceOptions so;
    so.error_scale = 0;  // from the sequence itself
    so.view_step_cost = a.sequence_view_cost;
    decoded = DecodeEstimatesAsSequence(bank, so, &e);
    std::printf("sequence of %d frames: class %s (path cost %.4g)\n", e.size(), decoded->grasp_class.c_str(),
                decoded->cost);
  }
  const bool want_sd = !a.json.empty();
  const EstimateUncertainty u = want_sd ? ComputeUncertainty(bank, e, a.mixture) : EstimateUncertainty{};

  const auto& names = AngleNames();
  nlohmann::json out = nlohmann::json::array();
  std::string csv = "input,selected_class,selected_view,selected_elevation,error";
  for (auto n : names) csv += fmt::format(",{}", n);
  csv += '\n';
  for (int i = 0; i < e.size(); ++i) {
    const ModuleKey& k = bank.modules()[e.selected[i]].key;
    const float err = e.errors(i, e.selected[i]);
    std::string angles;
    nlohmann::json jangles = nlohmann::json::object();
    for (int j = 0; j < kNumAngles; ++j) {
      angles += fmt::format(" {}={:.1f}", names[j], e.angles(i, j));
      jangles[std::string(names[j])] = e.angles(i, j);
    }
    if (a.csv.empty() && a.json.empty())
      std::printf("%s: %s view %g (err %.3g)%s\n", in.names[i].c_str(), k.grasp_class.c_str(), k.azimuth_deg, err,
                  angles.c_str());
    csv += fmt::format("{},{},{:g},{:g},{:.6g}", in.names[i], k.grasp_class, k.azimuth_deg, k.elevation_deg, err);
    for (int j = 0; j < kNumAngles; ++j) csv += fmt::format(",{:.4f}", e.angles(i, j));
    csv += '\n';
    nlohmann::json errors = nlohmann::json::object();
    for (int m = 0; m < bank.num_modules(); ++m) errors[bank.modules()[m].key.Label()] = e.errors(i, m);
    nlohmann::json row = {{"input", in.names[i]},
                          {"selected_class", k.grasp_class},
                          {"selected_view", k.azimuth_deg},
                          {"selected_elevation", k.elevation_deg},
                          {"angles", jangles},
                          {"errors", errors}};
    if (want_sd) {
      nlohmann::json kernel_sd = nlohmann::json::object(), mixture_sd = nlohmann::json::object();
      for (int j = 0; j < kNumAngles; ++j) {
        kernel_sd[std::string(names[j])] = u.kernel_sd(i, j);
        mixture_sd[std::string(names[j])] = u.mixture_sd(i, j);
      }
      row["angle_sd"] = kernel_sd;
      row["mixture_sd"] = mixture_sd;
    }
    if (want_sd && a.mixture) {
      // The selected module's own kernels only (no zero-prior padding).
      const int kernels = bank.modules()[e.selected[i]].inverse.kernels();
      const size_t kmax = size_t(u.max_kernels);
      nlohmann::json kernels_json = nlohmann::json::array();
      for (int c = 0; c < kernels; ++c) {
        const size_t at = (size_t(i) * kmax + c) * kNumAngles;
        kernels_json.push_back({{"prior", u.priors[size_t(i) * kmax + c]},
                                {"mean", std::vector<float>(u.means.begin() + at, u.means.begin() + at + kNumAngles)},
                                {"sd", std::vector<float>(u.sds.begin() + at, u.sds.begin() + at + kNumAngles)}});
      }
      row["mixture"] = kernels_json;
    }
    out.push_back(std::move(row));
  }
  if (!a.csv.empty()) WriteFileAtomic(a.csv, csv);
  if (!a.json.empty()) {
    nlohmann::json doc{{"version", kVersion}, {"model", a.model}, {"estimates", out}};
    if (decoded)
      doc["sequence"] = {{"grasp_class", decoded->grasp_class},
                         {"cost", decoded->cost},
                         {"view_step_cost", a.sequence_view_cost}};
    WriteFileAtomic(a.json, DumpJson(doc, 2) + "\n");
  }
  if (!a.render.empty()) {
    HandModel hand = HandModel::Load(a.hand.empty() ? HandModel::DefaultPath() : std::filesystem::path(a.hand));
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    std::vector<SheetCell> cells;
    for (int i = 0; i < e.size(); ++i) {
      const ModuleKey& k = bank.modules()[e.selected[i]].key;
      SheetCell c;
      c.input = GrayImage(w, h);
      std::copy_n(in.pixels.data() + size_t(i) * w * h, size_t(w) * h, c.input.pixels.data());
      c.estimate = e.angles.row(i).transpose().cast<double>();
      c.view = {k.azimuth_deg, k.elevation_deg};
      c.caption = fmt::format("{} {:g}", k.grasp_class, k.azimuth_deg);
      cells.push_back(std::move(c));
    }
    WritePng(a.render, PoseSheet(hand, ro, cells, a.columns));
  }
  for (const auto& p : {a.csv, a.json, a.render})
    if (!p.empty()) std::printf("estimate: wrote %s\n", p.c_str());
}

}  // namespace

void AddEstimateCommand(CLI::App& app) {
  auto a = std::make_shared<EstimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "estimate", "Estimate the 16 joint angles, the grasp class and the viewpoint of gray images\n"
                  "(PNG files of the training size, or HDF5 data sets: every frame).");
  cmd->add_option("model", a->model, "Model file from 'grasptune train'")->required();
  cmd->add_option("inputs", a->inputs, "PNG images or .h5 data sets")->required();
  cmd->add_option("--csv", a->csv, "Write one row per image: selected class, view, error, angles");
  cmd->add_option("--json", a->json,
                  "Write estimates as JSON: every module's error and, per angle, the standard deviation of the "
                  "selected module's most probable kernel (angle_sd) and of its whole mixture (mixture_sd)");
  cmd->add_flag("--mixture", a->mixture,
                "With --json: also the selected module's whole mixture (prior, mean and SD of every kernel)");
  cmd->add_option("--render", a->render, "Write a PNG: each input beside a rendering of its estimated pose");
  cmd->add_option("--columns", a->columns, "Images per row of the --render sheet")->capture_default_str();
  cmd->add_option("--hand", a->hand, "Hand model for --render (glTF; default data/hand/right.glb)");
  cmd->add_option("--soft", a->soft, "Soft combination of all modules with this temperature (0: off)");
  cmd->add_flag("--sequence", a->sequence,
                "Decode the inputs, in the order given, as one action: one grasp class for all, a view that moves at "
                "most to a neighbouring module's between frames (Viterbi over the modules' reconstruction errors); "
                "frame by frame (the paper's selection) without it");
  cmd->add_option("--sequence-view-cost", a->sequence_view_cost,
                  "With --sequence: the cost of a view step between frames, in units of the frames' median smallest "
                  "error (inf: the view of the first frame throughout)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { RunEstimate(*a); });
}

}  // namespace grasptune
