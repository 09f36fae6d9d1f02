// grasptune estimate: joint angles, grasp class and viewpoint of new images.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/cli.h"
#include "dataset/dataset.h"
#include "model/trained_model.h"
#include "reproduce/report_pictures.h"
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
  std::string readout = "prior";
};

struct Inputs {
  ModelFrames frames;            // what the model reads (model/trained_model.h)
  std::vector<GrayImage> shown;  // per input, for --render: the frame as given (fitted to the model's size), its box drawn
};

bool IsHdf5(const std::string& path) {
  return path.size() > 3 && (path.ends_with(".h5") || path.ends_with(".hdf5"));
}

// The frame as given, fitted into the cell, with the box the model used.
GrayImage Shown(const GrayImage& g, const std::optional<Framing>& framing, int width, int height) {
  GrayImage shown = FitImage(g, width, height, 0);
  if (!framing) return shown;
  const Framing& f = *framing;
  const double s = std::min(double(width) / g.width, double(height) / g.height);
  const double ox = (width - g.width * s) / 2, oy = (height - g.height * s) / 2;
  const int x0 = std::clamp(int(std::floor(ox + f.box_x * s)), 0, width - 1);
  const int y0 = std::clamp(int(std::floor(oy + f.box_y * s)), 0, height - 1);
  const int x1 = std::clamp(int(std::ceil(ox + (f.box_x + f.box_w) * s)) - 1, 0, width - 1);
  const int y1 = std::clamp(int(std::ceil(oy + (f.box_y + f.box_h) * s)) - 1, 0, height - 1);
  for (int x = x0; x <= x1; ++x) shown.at(x, y0) = shown.at(x, y1) = 255;
  for (int y = y0; y <= y1; ++y) shown.at(x0, y) = shown.at(x1, y) = 255;
  return shown;
}

void Add(const TrainedModel& model, const GrayImage& g, std::string name, bool render, Inputs* in) {
  AddFrame(model, g, std::move(name), &in->frames);
  if (render) in->shown.push_back(Shown(g, in->frames.framing.back(), model.width(), model.height()));
}

Inputs ReadInputs(const TrainedModel& model, const std::vector<std::string>& paths, bool render) {
  Inputs in{NoFrames(model), {}};
  for (const auto& path : paths) {
    if (IsHdf5(path)) {
      Dataset d = ReadDataset(path);
      if (d.width != model.width() || d.height != model.height())
        Fail("input '{}' is {}x{}, the model was trained on {}x{} images (a data set must match; a PNG is fitted)",
             path, d.width, d.height, model.width(), model.height());
      for (size_t i = 0; i < d.size(); ++i) {
        GrayImage g(d.width, d.height);
        std::copy_n(d.image(i), g.pixels.size(), g.pixels.data());
        Add(model, g, fmt::format("{}[{}]", path, i), render, &in);
      }
    } else {
      // Any PNG, to 8-bit gray (util/image.h), found or fitted by AddFrame.
      Add(model, ReadPngGray(path), path, render, &in);
    }
  }
  return in;
}

void RunEstimate(const EstimateArgs& a) {
  if (a.mixture && a.json.empty()) Fail("--mixture: the mixture is written into --json, which is not given");
  for (const auto& [path, what] : {std::pair{a.csv, "CSV output"}, {a.json, "JSON output"}, {a.render, "render output"}})
    if (!path.empty()) CheckWritable(path, what);
  const TrainedModel model = LoadTrainedModel(a.model);
  const ModuleBank& bank = model.bank;
  const int w = model.width(), h = model.height();
  Inputs in = ReadInputs(model, a.inputs, !a.render.empty());
  const bool want_sd = !a.json.empty();
  ModelEstimateRequest request;
  if (a.soft != 0) request.soft = a.soft;
  if (a.sequence) request.sequence_view_cost = a.sequence_view_cost;
  if (a.readout == "peak") request.readout = MdnReadout::kHighestPeak;
  request.threads = a.threads;
  request.uncertainty = want_sd;
  request.mixture = want_sd && a.mixture;
  const ModelEstimate got = EstimateFrames(model, in.frames, request);
  const Estimates& e = got.estimates;
  const EstimateUncertainty& u = got.uncertainty;
  const std::optional<SequenceDecoding>& decoded = got.sequence;
  if (decoded)
    std::printf("sequence of %d frames: class %s (path cost %.4g)\n", e.size(), decoded->grasp_class.c_str(),
                decoded->cost);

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
      std::printf("%s: %s view %g (err %.3g)%s\n", in.frames.names[size_t(i)].c_str(), k.grasp_class.c_str(), k.azimuth_deg, err,
                  angles.c_str());
    csv += fmt::format("{},{},{:g},{:g},{:.6g}", in.frames.names[size_t(i)], k.grasp_class, k.azimuth_deg, k.elevation_deg, err);
    for (int j = 0; j < kNumAngles; ++j) csv += fmt::format(",{:.4f}", e.angles(i, j));
    csv += '\n';
    nlohmann::json errors = nlohmann::json::object();
    for (int m = 0; m < bank.num_modules(); ++m) errors[bank.modules()[m].key.Label()] = e.errors(i, m);
    nlohmann::json row = {{"input", in.frames.names[size_t(i)]},
                          {"selected_class", k.grasp_class},
                          {"selected_view", k.azimuth_deg},
                          {"selected_elevation", k.elevation_deg},
                          {"angles", jangles},
                          {"errors", errors}};
    if (in.frames.framing[size_t(i)]) row["frame_box"] = in.frames.framing[size_t(i)]->ToJson();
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
      c.input = std::move(in.shown[size_t(i)]);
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
                  "(PNG files, or HDF5 data sets of the training size: every frame). A model trained with\n"
                  "image normalisation finds the hand in a PNG of any size (--json: its frame_box).");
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
  cmd->add_option("--readout", a->readout,
                  "Each module's candidate: prior (the mean of the kernel of largest prior, the paper's) or peak "
                  "(largest prior / sigma^16, Bishop 1994 eq. 48; double precision, slower; --json's SDs stay the "
                  "largest prior's kernel's)")
      ->check(CLI::IsMember({"prior", "peak"}))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { RunEstimate(*a); });
}

}  // namespace grasptune
