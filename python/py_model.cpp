// grasptune.train, Model (a trained module bank), Estimate, load_model.
#include <cmath>
#include <memory>
#include <optional>
#include <array>
#include <variant>

#include <nlohmann/json.hpp>

#include "bank/bank_description.h"
#include "bank/module_bank.h"
#include "experiments/bank_builder.h"
#include "experiments/model_evaluation.h"
#include "experiments/train_request.h"
#include "model/trained_model.h"
#include "experiments/results_files.h"
#include "pose/angles.h"
#include "py_common.h"
#include "py_dataset.h"
#include "util/json_text.h"

namespace grasptune::python {
namespace {

py::object JsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(DumpJson(j)); }

// A model as every caller holds it (model/trained_model.h).
struct PyModel {
  TrainedModel model;
};

PyModel Wrap(ModuleBank bank, const std::string& source) { return {WrapTrainedModel(std::move(bank), source)}; }

// The result of Model.estimate: numpy arrays owning their memory.
struct PyEstimate {
  py::array_t<float> angles, errors, view, elevation, angle_sd, mixture_sd;
  py::array_t<int32_t> grasp_class, module;
  std::vector<std::string> class_names, module_labels;
  py::object mixture_priors = py::none(), mixture_means = py::none(), mixture_sds = py::none();
  py::object frame_box = py::none();
};

template <typename T>
py::array_t<T> Copy(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy_n(data, a.size(), a.mutable_data());
  return a;
}

PyEstimate Estimate(const PyModel& pm, py::array images, std::optional<double> soft, int threads, bool mixture,
                    std::optional<double> sequence, const std::string& readout) {
  const TrainedModel& m = pm.model;
  const char kind = images.dtype().kind();
  const bool is_uint8 = kind == 'u' && images.itemsize() == 1;
  if (!is_uint8 && kind != 'f')
    Fail("estimate: images must be uint8 or float (values in [0, 1]) (N, H, W) or (H, W), got dtype {}",
         std::string(py::str(images.dtype())));
  if (images.ndim() != 2 && images.ndim() != 3)
    Fail("estimate: images must have shape (N, H, W) or (H, W), got {} dimensions", images.ndim());
  py::array_t<uint8_t, py::array::c_style> img;
  if (is_uint8) {
    img = py::array_t<uint8_t, py::array::c_style>::ensure(images);
  } else {
    // Float images in [0, 1] (the scale the features use) are rounded to the
    // 8-bit gray levels the model was trained on.
    auto f = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(images);
    std::vector<py::ssize_t> shape(f.shape(), f.shape() + f.ndim());
    img = py::array_t<uint8_t, py::array::c_style>(shape);
    const double* in = f.data();
    uint8_t* out = img.mutable_data();
    for (py::ssize_t i = 0; i < f.size(); ++i) {
      const double v = in[i];
      if (!(v >= 0 && v <= 1))
        Fail("estimate: float images must hold values in [0, 1]; element {} is {}", i, v);
      out[i] = uint8_t(std::lround(v * 255));
    }
  }
  const int h = int(img.shape(img.ndim() - 2)), w = int(img.shape(img.ndim() - 1));
  const size_t n = img.ndim() == 3 ? size_t(img.shape(0)) : 1;
  if (w < 1 || h < 1) Fail("estimate: images of {}x{} pixels", w, h);
  ModelEstimateRequest request;
  request.soft = soft;
  request.sequence_view_cost = sequence;
  if (readout == "peak")
    request.readout = MdnReadout::kHighestPeak;
  else if (readout != "prior")
    Fail("estimate: readout must be 'prior' or 'peak', got '{}'", readout);
  request.threads = threads;
  request.mixture = mixture;
  ModelEstimate got;
  ModelFrames frames = NoFrames(m);
  {
    py::gil_scoped_release release;
    // As `grasptune estimate` reads a frame: a model that normalises finds
    // the hand in a frame of any size; another fits it to its size.
    GrayImage g(w, h);
    for (size_t i = 0; i < n; ++i) {
      std::copy_n(img.data() + i * g.pixels.size(), g.pixels.size(), g.pixels.data());
      AddFrame(m, g, img.ndim() == 2 ? std::string("images") : fmt::format("images[{}]", i), &frames);
    }
    got = EstimateFrames(m, frames, request);
  }
  const Estimates& e = got.estimates;
  const EstimateUncertainty& u = got.uncertainty;
  PyEstimate out;
  const auto rows = py::ssize_t(n);
  const int modules = m.bank.num_modules();
  out.angles = Copy(e.angles.data(), {rows, kNumAngles});
  out.errors = Copy(e.errors.data(), {rows, py::ssize_t(modules)});
  out.angle_sd = Copy(u.kernel_sd.data(), {rows, kNumAngles});
  out.mixture_sd = Copy(u.mixture_sd.data(), {rows, kNumAngles});
  out.class_names = m.Classes();
  out.module_labels = m.ModuleLabels();
  out.grasp_class = py::array_t<int32_t>(rows);
  out.module = py::array_t<int32_t>(rows);
  out.view = py::array_t<float>(rows);
  out.elevation = py::array_t<float>(rows);
  for (size_t i = 0; i < n; ++i) {
    const ModuleKey& k = m.bank.modules()[e.selected[i]].key;
    const auto c = std::find(out.class_names.begin(), out.class_names.end(), k.grasp_class);
    out.grasp_class.mutable_at(i) = int32_t(c - out.class_names.begin());
    out.module.mutable_at(i) = e.selected[i];
    out.view.mutable_at(i) = float(k.azimuth_deg);
    out.elevation.mutable_at(i) = float(k.elevation_deg);
  }
  if (m.bank.normalizer().enabled()) {
    py::array_t<int32_t> box({rows, py::ssize_t(4)});
    for (size_t i = 0; i < n; ++i) {
      const Framing& f = *frames.framing[i];
      for (int j = 0; j < 4; ++j) box.mutable_at(i, j) = std::array{f.box_x, f.box_y, f.box_w, f.box_h}[size_t(j)];
    }
    out.frame_box = box;
  }
  if (mixture) {
    const auto k = py::ssize_t(u.max_kernels);
    out.mixture_priors = Copy(u.priors.data(), {rows, k});
    out.mixture_means = Copy(u.means.data(), {rows, k, kNumAngles});
    out.mixture_sds = Copy(u.sds.data(), {rows, k, kNumAngles});
  }
  return out;
}

SplitOptions SplitFrom(const std::variant<std::string, std::tuple<int, int, int>>& split) {
  if (const auto* text = std::get_if<std::string>(&split)) return ParseSplit(*text, "split");
  const auto& [train, validation, test] = std::get<std::tuple<int, int, int>>(split);
  SplitOptions s;
  s.train = train;
  s.validation = validation;
  s.test = test;
  return s;
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<PyEstimate>(m, "Estimate",
                         "Estimates of N images: the selected module's pose, class and view, every module's\n"
                         "error, and each angle's standard deviation from the selected module's mixture.")
      .def("__len__", [](const PyEstimate& e) { return e.angles.shape(0); })
      .def_readonly("angles", &PyEstimate::angles, "(N, 16) float32, degrees")
      .def_readonly("grasp_class", &PyEstimate::grasp_class, "(N,) int32, index into class_names")
      .def_readonly("class_names", &PyEstimate::class_names)
      .def_readonly("view", &PyEstimate::view, "(N,) float32, azimuth of the selected module (degrees)")
      .def_readonly("elevation", &PyEstimate::elevation, "(N,) float32, its elevation (degrees)")
      .def_readonly("module", &PyEstimate::module, "(N,) int32, index of the selected module")
      .def_readonly("module_labels", &PyEstimate::module_labels)
      .def_readonly("errors", &PyEstimate::errors, "(N, modules) float32, squared feature error per module")
      .def_readonly("angle_sd", &PyEstimate::angle_sd,
                    "(N, 16) float32, SD of the selected module's most probable kernel (degrees)")
      .def_readonly("mixture_sd", &PyEstimate::mixture_sd,
                    "(N, 16) float32, SD of the selected module's whole mixture (degrees)")
      .def_readonly("mixture_priors", &PyEstimate::mixture_priors,
                    "(N, K) float32 with mixture=True (zero for kernels a smaller module lacks), else None")
      .def_readonly("mixture_means", &PyEstimate::mixture_means, "(N, K, 16) float32 with mixture=True, else None")
      .def_readonly("mixture_sds", &PyEstimate::mixture_sds, "(N, K, 16) float32 with mixture=True, else None")
      .def_readonly("frame_box", &PyEstimate::frame_box,
                    "(N, 4) int32 (x, y, width, height) of the hand's box in each image as given, where the model\n"
                    "normalises its frames (as `estimate --json` frame_box), else None");

  py::class_<PyModel>(m, "Model", "A trained module bank (the command line's model file).")
      .def("estimate", &Estimate, py::arg("images"), py::kw_only(), py::arg("soft") = py::none(),
           py::arg("threads") = 0, py::arg("mixture") = false, py::arg("sequence") = py::none(),
           py::arg("readout") = "prior",
           "Estimates images (N, H, W) or one (H, W): uint8, or float with values in [0, 1] (rounded to 8-bit levels), "
           "read as `grasptune estimate` reads a PNG: a model that normalises finds the hand in an image of any size "
           "(frame_box), another fits it to image_size. "
           "sequence=C decodes the N images, in order, as one action (one class, a view that moves at most to a "
           "neighbouring module's per frame at cost C; as `estimate --sequence --sequence-view-cost C`). "
           "readout='peak' reads each module's candidate as Bishop's eq. 48 (as `estimate --readout peak`).")
      .def(
          "save",
          [](const PyModel& model, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            OnFile(path, false, [&] { model.model.bank.Save(path); });
          },
          py::arg("path"), "Writes the model file (atomically), as `grasptune train -o`.")
      .def_property_readonly("source", [](const PyModel& model) { return model.model.source; })
      .def_property_readonly("image_size", [](const PyModel& model) { return std::pair(model.model.width(), model.model.height()); })
      .def_property_readonly("class_names", [](const PyModel& model) { return model.model.Classes(); })
      .def_property_readonly("views", [](const PyModel& model) { return model.model.Views(); })
      .def_property_readonly("module_labels",
                             [](const PyModel& model) { return model.model.ModuleLabels(); })
      .def_property_readonly("info", [](const PyModel& model) { return JsonToPython(DescribeBank(model.model.bank)); },
                             "What `grasptune info --json` prints: modules, grids, summaries, features, split.")
      .def("describe", [](const PyModel& model) { return DescribeBankText(model.model.bank, model.model.source); },
           "What `grasptune info` prints.")
      .def("__repr__", [](const PyModel& model) {
        return fmt::format("<grasptune.Model {} modules, {} {} features, {}x{} images>", model.model.bank.num_modules(),
                           model.model.bank.extractor().output_dim(), model.model.bank.extractor().name(),
                           model.model.width(), model.model.height());
      });

  m.def(
      "load_model",
      [](const std::filesystem::path& path) {
        py::gil_scoped_release release;
        return OnFile(path, true, [&] { return PyModel{LoadTrainedModel(path)}; });
      },
      py::arg("path"), "Reads a model file written by `grasptune train` or Model.save.");

  m.def(
      "evaluate",
      [](const PyModel& model, const PyDataset& data, std::optional<std::vector<double>> views,
         std::optional<std::string> paper, std::optional<double> soft, int threads) {
        // As `grasptune eval MODEL DATA --json` (experiments/model_evaluation.h).
        EvaluateRequest request;
        request.views = views.value_or(std::vector<double>{});
        request.soft = soft;
        request.paper = paper.value_or("");
        request.threads = threads;
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          const Evaluation ev = EvaluateModel(model.model, data.data, data.source, request);
          j = EvaluationJson(ev, model.model, data.source, request);
        }
        return JsonToPython(j);
      },
      py::arg("model"), py::arg("dataset"), py::kw_only(), py::arg("views") = py::none(),
      py::arg("paper") = py::none(), py::arg("soft") = py::none(), py::arg("threads") = 0,
      "Evaluates the model on the test actions it recorded, as `grasptune eval --json`: a dict with\n"
      "'rows' (per class and view: frames, rms, enorm_mean, enorm_std, esel_pct, joint_rmse, paper) and\n"
      "'confusion'. paper: 'DA-TEST', 'DV-TEST-1' or 'DV-TEST-2' puts the paper's figures in each row.");

  m.def(
      "train",
      [](const PyDataset& data, std::optional<std::vector<std::string>> classes, std::vector<double> views,
         double elevation, const std::variant<std::string, std::tuple<int, int, int>>& split, uint64_t seed,
         int components, const std::string& features, const std::string& preset, bool quick, int threads,
         std::optional<std::vector<int>> mdn_hidden, std::optional<std::vector<int>> mdn_kernels,
         std::optional<std::vector<int>> mlp_hidden, std::optional<std::string> mdn_optimizer,
         std::optional<std::string> mdn_select, std::optional<std::string> mdn_skip, std::optional<int> mdn_iterations,
         std::optional<int> mlp_iterations, std::optional<int> mdn_patience, std::optional<int> mlp_patience,
         bool progress) {
        // As `grasptune train`, option for option (experiments/train_request.h).
        TrainRequest r;
        r.classes = classes ? *classes : data.data.class_names;
        r.views = views;
        r.elevation = elevation;
        const SplitOptions parts = SplitFrom(split);
        r.split_train = parts.train;
        r.split_validation = parts.validation;
        r.split_test = parts.test;
        r.seed = seed;
        r.components = components;
        r.features = features;
        r.preset = preset;
        r.quick = quick;
        r.threads = threads;
        r.mdn_hidden = mdn_hidden.value_or(std::vector<int>{});
        r.mdn_kernels = mdn_kernels.value_or(std::vector<int>{});
        r.mlp_hidden = mlp_hidden.value_or(std::vector<int>{});
        r.mdn_optimizer = mdn_optimizer.value_or("");
        r.mdn_select = mdn_select.value_or("");
        r.mdn_skip = mdn_skip.value_or("");
        r.mdn_iterations = mdn_iterations.value_or(-1);
        r.mlp_iterations = mlp_iterations.value_or(-1);
        r.mdn_patience = mdn_patience.value_or(-1);
        r.mlp_patience = mlp_patience.value_or(-1);
        const BankSpec spec = ToBankSpec(r);
        const long jobs = long(spec.classes.size() * spec.views.size()) *
                          long(spec.train.mdn_hidden.size() * spec.train.mdn_kernels.size() +
                               spec.train.mlp_hidden.size());
        py::gil_scoped_release release;
        Progress bar("train", jobs, progress);
        ModuleBank bank = BuildBank(data.data, data.source, spec, nullptr, bar.callback());
        bar.Finish();
        return Wrap(std::move(bank), "<trained>");
      },
      py::arg("dataset"), py::kw_only(), py::arg("classes") = py::none(),
      py::arg("views") = std::vector<double>{0}, py::arg("elevation") = 0.0,
      py::arg("split") = std::tuple<int, int, int>{5, 5, 10}, py::arg("seed") = 1, py::arg("components") = 0,
      py::arg("features") = "pca", py::arg("preset") = "best", py::arg("quick") = false, py::arg("threads") = 0,
      py::arg("mdn_hidden") = py::none(), py::arg("mdn_kernels") = py::none(), py::arg("mlp_hidden") = py::none(),
      py::arg("mdn_optimizer") = py::none(), py::arg("mdn_select") = py::none(), py::arg("mdn_skip") = py::none(),
      py::arg("mdn_iterations") = py::none(), py::arg("mlp_iterations") = py::none(),
      py::arg("mdn_patience") = py::none(), py::arg("mlp_patience") = py::none(), py::arg("progress") = true,
      "Trains a module bank on the data set, as `grasptune train` (classes default to the data set's).");
}

}  // namespace grasptune::python
