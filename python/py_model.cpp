// grasptune.train, Model (a trained module bank), Estimate, load_model.
#include <cmath>
#include <memory>
#include <optional>
#include <variant>

#include <nlohmann/json.hpp>

#include "bank/sequence_decoding.h"
#include "bank/bank_description.h"
#include "bank/module_bank.h"
#include "bank/uncertainty.h"
#include "experiments/bank_builder.h"
#include "experiments/presets.h"
#include "experiments/results_files.h"
#include "hand/angles.h"
#include "nn/optimizer.h"
#include "py_common.h"
#include "py_dataset.h"
#include "util/json_text.h"

namespace grasptune::python {
namespace {

py::object JsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(DumpJson(j)); }

struct PyModel {
  ModuleBank bank;
  int width = 0, height = 0;
  std::string source;  // the file it was read from, or "<trained>"
};

PyModel Wrap(ModuleBank bank, const std::string& source) {
  PyModel m{std::move(bank), 0, 0, source};
  // As `grasptune estimate`: the image size the bank records.
  m.width = m.bank.info().value("image_width", 98);
  m.height = m.bank.info().value("image_height", 135);
  if (m.width * m.height != m.bank.pixels())
    Fail("model '{}' records {}x{} images but its extractor reads {} pixels", source, m.width, m.height,
         m.bank.pixels());
  return m;
}

// The result of Model.estimate: numpy arrays owning their memory.
struct PyEstimate {
  py::array_t<float> angles, errors, view, elevation, angle_sd, mixture_sd;
  py::array_t<int32_t> grasp_class, module;
  std::vector<std::string> class_names, module_labels;
  py::object mixture_priors = py::none(), mixture_means = py::none(), mixture_sds = py::none();
};

template <typename T>
py::array_t<T> Copy(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy_n(data, a.size(), a.mutable_data());
  return a;
}

PyEstimate Estimate(const PyModel& m, py::array images, std::optional<double> soft, int threads, bool mixture,
                    std::optional<double> sequence) {
  const char kind = images.dtype().kind();
  const bool is_uint8 = kind == 'u' && images.itemsize() == 1;
  if (!is_uint8 && kind != 'f')
    Fail("estimate: images must be uint8 or float (values in [0, 1]) (N, {}, {}) or ({}, {}), got dtype {}",
         m.height, m.width, m.height, m.width, std::string(py::str(images.dtype())));
  if (images.ndim() != 2 && images.ndim() != 3)
    Fail("estimate: images must have shape (N, {}, {}) or ({}, {}), got {} dimensions", m.height, m.width,
         m.height, m.width, images.ndim());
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
  // The command line's message for a PNG of the wrong size.
  if (w != m.width || h != m.height)
    Fail("input '{}' is {}x{}, the model was trained on {}x{} images", "images", w, h, m.width, m.height);
  EstimateOptions options;
  options.threads = threads;
  if (soft) {
    if (!(*soft > 0)) Fail("estimate: soft must be a positive temperature, got {}", *soft);
    options.soft_combination = true;
    options.temperature = *soft;
  }
  if (sequence && soft) Fail("estimate: sequence and soft: choose one way of combining the modules");
  std::string why;
  if (!options.IsValid(&why)) Fail("estimate: {}", why);
  Estimates e;
  EstimateUncertainty u;
  {
    py::gil_scoped_release release;
    e = m.bank.Estimate(img.data(), n, options);
    if (sequence) {
      SequenceOptions so;
      so.error_scale = 0;  // from the sequence itself
      so.view_step_cost = *sequence;
      DecodeEstimatesAsSequence(m.bank, so, &e);
    }
    u = ComputeUncertainty(m.bank, e, mixture);
  }
  PyEstimate out;
  const auto rows = py::ssize_t(n);
  const int modules = m.bank.num_modules();
  out.angles = Copy(e.angles.data(), {rows, kNumAngles});
  out.errors = Copy(e.errors.data(), {rows, py::ssize_t(modules)});
  out.angle_sd = Copy(u.kernel_sd.data(), {rows, kNumAngles});
  out.mixture_sd = Copy(u.mixture_sd.data(), {rows, kNumAngles});
  out.class_names = BankClasses(m.bank);
  for (const Module& mod : m.bank.modules()) out.module_labels.push_back(mod.key.Label());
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
      .def_readonly("mixture_sds", &PyEstimate::mixture_sds, "(N, K, 16) float32 with mixture=True, else None");

  py::class_<PyModel>(m, "Model", "A trained module bank (the command line's model file).")
      .def("estimate", &Estimate, py::arg("images"), py::kw_only(), py::arg("soft") = py::none(),
           py::arg("threads") = 0, py::arg("mixture") = false, py::arg("sequence") = py::none(),
           "Estimates images of the model's size, (N, H, W) or one (H, W): uint8, or float with values in [0, 1] (rounded to 8-bit levels). "
           "sequence=C decodes the N images, in order, as one action (one class, a view that moves at most to a "
           "neighbouring module's per frame at cost C; as `estimate --sequence --sequence-view-cost C`).")
      .def(
          "save",
          [](const PyModel& model, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            OnFile(path, false, [&] { model.bank.Save(path); });
          },
          py::arg("path"), "Writes the model file (atomically), as `grasptune train -o`.")
      .def_property_readonly("source", [](const PyModel& model) { return model.source; })
      .def_property_readonly("image_size", [](const PyModel& model) { return std::pair(model.width, model.height); })
      .def_property_readonly("class_names", [](const PyModel& model) { return BankClasses(model.bank); })
      .def_property_readonly("views", [](const PyModel& model) { return BankViews(model.bank); })
      .def_property_readonly("module_labels",
                             [](const PyModel& model) {
                               std::vector<std::string> labels;
                               for (const Module& mod : model.bank.modules()) labels.push_back(mod.key.Label());
                               return labels;
                             })
      .def_property_readonly("info", [](const PyModel& model) { return JsonToPython(DescribeBank(model.bank)); },
                             "What `grasptune info --json` prints: modules, grids, summaries, features, split.")
      .def("describe", [](const PyModel& model) { return DescribeBankText(model.bank, model.source); },
           "What `grasptune info` prints.")
      .def("__repr__", [](const PyModel& model) {
        return fmt::format("<grasptune.Model {} modules, {} {} features, {}x{} images>", model.bank.num_modules(),
                           model.bank.extractor().output_dim(), model.bank.extractor().name(), model.width,
                           model.height);
      });

  m.def(
      "load_model",
      [](const std::filesystem::path& path) {
        py::gil_scoped_release release;
        return OnFile(path, true, [&] { return Wrap(ModuleBank::Load(path), path.string()); });
      },
      py::arg("path"), "Reads a model file written by `grasptune train` or Model.save.");

  m.def(
      "evaluate",
      [](const PyModel& model, const PyDataset& data, std::optional<std::vector<double>> views,
         std::optional<std::string> paper, std::optional<double> soft, int threads) {
        // As `grasptune eval MODEL DATA --json`: the test actions the model
        // recorded, its classes, its module views unless `views` is given.
        EstimateOptions options;
        options.threads = threads;
        if (soft) {
          if (!(*soft > 0)) Fail("evaluate: soft must be a positive temperature, got {}", *soft);
          options.soft_combination = true;
          options.temperature = *soft;
        }
        std::string why;
        if (!options.IsValid(&why)) Fail("evaluate: {}", why);
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          const Evaluation ev = EvaluateBank(model.bank, data.data, data.source, BankClasses(model.bank),
                                             views ? *views : BankViews(model.bank), options);
          j = EvaluationToJson(ev, model.source, data.source, paper.value_or(""), soft.value_or(0));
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
         std::optional<std::string> mdn_select, std::optional<int> mdn_iterations,
         std::optional<int> mlp_iterations, std::optional<int> mdn_patience, std::optional<int> mlp_patience,
         bool progress) {
        // As `grasptune train`, option for option.
        BankSpec spec;
        spec.classes = classes ? *classes : data.data.class_names;
        spec.views = views;
        spec.elevation = elevation;
        spec.split = SplitFrom(split);
        spec.seed = seed;
        spec.components = components;
        spec.features = features;
        spec.train = BankPreset(preset);
        spec.train.threads = threads;
        if (quick) spec.train.UseQuickGrid();
        if (mdn_iterations) spec.train.mdn.optimizer_options.max_iterations = *mdn_iterations;
        if (mlp_iterations) spec.train.mlp.optimizer_options.max_iterations = *mlp_iterations;
        if (mdn_hidden) spec.train.mdn_hidden = *mdn_hidden;
        if (mdn_kernels) spec.train.mdn_kernels = *mdn_kernels;
        if (mlp_hidden) spec.train.mlp_hidden = *mlp_hidden;
        if (mdn_optimizer) spec.train.mdn.optimizer = StringToOptimizerType(*mdn_optimizer);
        if (mdn_patience) spec.train.mdn.optimizer_options.patience = *mdn_patience;
        if (mlp_patience) spec.train.mlp.optimizer_options.patience = *mlp_patience;
        if (mdn_select) {
          if (*mdn_select != "estimate" && *mdn_select != "likelihood")
            Fail("mdn_select: expected 'estimate' or 'likelihood', got '{}'", *mdn_select);
          spec.train.select_mdn_by_estimate = *mdn_select == "estimate";
        }
        std::string why;
        if (!spec.IsValid(&why)) Fail("train: {}", why);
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
      py::arg("split") = std::tuple<int, int, int>{5, 5, 10}, py::arg("seed") = 1, py::arg("components") = 30,
      py::arg("features") = "pca", py::arg("preset") = "best", py::arg("quick") = false, py::arg("threads") = 0,
      py::arg("mdn_hidden") = py::none(), py::arg("mdn_kernels") = py::none(), py::arg("mlp_hidden") = py::none(),
      py::arg("mdn_optimizer") = py::none(), py::arg("mdn_select") = py::none(),
      py::arg("mdn_iterations") = py::none(), py::arg("mlp_iterations") = py::none(),
      py::arg("mdn_patience") = py::none(), py::arg("mlp_patience") = py::none(), py::arg("progress") = true,
      "Trains a module bank on the data set, as `grasptune train` (classes default to the data set's).");
}

}  // namespace grasptune::python
