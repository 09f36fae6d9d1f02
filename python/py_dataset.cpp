// grasptune.Dataset, generate, save_dataset, load_dataset.
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "dataset/dataset.h"
#include "dataset/dataset_presets.h"
#include "dataset/dataset_subset.h"
#include "dataset/generator.h"
#include "grasp/grasp_table_json.h"
#include "pose/angles.h"
#include "py_common.h"
#include "py_dataset.h"
#include "util/atomic_file.h"

namespace grasptune::python {
namespace {

py::object JsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

// Copies a 1-D array of `n` values (any numeric dtype numpy can cast without
// loss of meaning) into `out`; `name` is the argument at fault.
template <typename T>
std::vector<T> Column(const py::handle& value, const std::string& name, py::ssize_t n) {
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) Fail("Dataset: '{}' is not a numeric array", name);
  if (a.ndim() != 1 || a.shape(0) != n)
    Fail("Dataset: '{}' must have shape ({},), got {} dimensions of {} values", name, n, a.ndim(), a.size());
  return std::vector<T>(a.data(), a.data() + n);
}

PyDataset MakeDataset(py::array images, py::array joints, py::object grasp_class, py::object view_azimuth_deg,
                      py::object action, py::object frame, std::vector<std::string> class_names,
                      py::object view_elevation_deg, std::optional<std::vector<std::string>> joint_names,
                      std::string source) {
  if (images.dtype().kind() != 'u' || images.itemsize() != 1)
    Fail("Dataset: images must be uint8 (N, H, W), got dtype {}", std::string(py::str(images.dtype())));
  if (images.ndim() != 3) Fail("Dataset: images must have shape (N, H, W), got {} dimensions", images.ndim());
  auto img = py::array_t<uint8_t, py::array::c_style>::ensure(images);
  const py::ssize_t n = img.shape(0);
  PyDataset out;
  out.source = std::move(source);
  Dataset& d = out.data;
  d.height = int(img.shape(1));
  d.width = int(img.shape(2));
  d.images.assign(img.data(), img.data() + img.size());
  auto j = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(joints);
  if (!j || j.ndim() != 2 || j.shape(0) != n || j.shape(1) != kNumAngles)
    Fail("Dataset: joints must have shape ({}, {})", n, kNumAngles);
  d.joints.assign(j.data(), j.data() + j.size());
  d.grasp_class = Column<int32_t>(grasp_class, "grasp_class", n);
  d.view_azimuth_deg = Column<float>(view_azimuth_deg, "view_azimuth_deg", n);
  d.view_elevation_deg = view_elevation_deg.is_none() ? std::vector<float>(size_t(n), 0.0f)
                                                      : Column<float>(view_elevation_deg, "view_elevation_deg", n);
  d.action = Column<int32_t>(action, "action", n);
  d.frame = Column<int32_t>(frame, "frame", n);
  d.class_names = std::move(class_names);
  if (joint_names) {
    d.joint_names = *joint_names;
  } else {
    for (auto name : AngleNames()) d.joint_names.emplace_back(name);
  }
  for (size_t i = 0; i < d.grasp_class.size(); ++i)
    if (d.grasp_class[i] < 0 || size_t(d.grasp_class[i]) >= d.class_names.size())
      Fail("Dataset: grasp_class[{}] = {} is not an index into class_names ({} names)", i, d.grasp_class[i],
           d.class_names.size());
  d.Validate(out.source);
  return out;
}

}  // namespace

void BindDataset(py::module_& m) {
  py::class_<PyDataset>(m, "Dataset",
                        "Frames with their joint angles and labels, as in the command line's HDF5 file.\n"
                        "Arrays are read-only views of the data set.")
      .def(py::init(&MakeDataset), py::arg("images"), py::arg("joints"), py::arg("grasp_class"),
           py::arg("view_azimuth_deg"), py::arg("action"), py::arg("frame"), py::arg("class_names"),
           py::arg("view_elevation_deg") = py::none(), py::arg("joint_names") = py::none(),
           py::arg("source") = "<python>",
           "A data set from arrays: images uint8 (N, H, W), joints (N, 16) degrees, per-frame labels (N,).")
      .def("__len__", [](const PyDataset& d) { return d.data.size(); })
      .def("__repr__",
           [](const PyDataset& d) {
             return fmt::format("<grasptune.Dataset {} frames of {}x{}, classes {}, from {}>", d.data.size(),
                                d.data.width, d.data.height, fmt::join(d.data.class_names, ","), d.source);
           })
      .def_property_readonly("images",
                             [](py::object self) {
                               const Dataset& d = self.cast<const PyDataset&>().data;
                               return View(d.images.data(), {py::ssize_t(d.size()), d.height, d.width}, self);
                             })
      .def_property_readonly("joints",
                             [](py::object self) {
                               const Dataset& d = self.cast<const PyDataset&>().data;
                               return View(d.joints.data(), {py::ssize_t(d.size()), kNumAngles}, self);
                             })
#define GT_COLUMN(field)                                                         \
  .def_property_readonly(#field, [](py::object self) {                           \
    const Dataset& d = self.cast<const PyDataset&>().data;                       \
    return View(d.field.data(), {py::ssize_t(d.field.size())}, self);            \
  })
      GT_COLUMN(grasp_class) GT_COLUMN(view_azimuth_deg) GT_COLUMN(view_elevation_deg) GT_COLUMN(action)
      GT_COLUMN(frame)
#undef GT_COLUMN
      .def_property_readonly("class_names", [](const PyDataset& d) { return d.data.class_names; })
      .def_property_readonly("joint_names", [](const PyDataset& d) { return d.data.joint_names; })
      .def_property_readonly("width", [](const PyDataset& d) { return d.data.width; })
      .def_property_readonly("height", [](const PyDataset& d) { return d.data.height; })
      .def_property_readonly("seed", [](const PyDataset& d) { return d.data.seed; })
      .def_property_readonly("version", [](const PyDataset& d) { return d.data.version; })
      .def_property_readonly("source", [](const PyDataset& d) { return d.source; })
      .def_property_readonly("generator_options",
                             [](const PyDataset& d) { return JsonToPython(d.data.generator_options_json); })
      .def(
          "subset",
          [](const PyDataset& d, std::optional<std::vector<std::string>> classes,
             std::optional<std::vector<double>> views, std::optional<std::vector<int>> actions) {
            DatasetSelection s;
            if (classes) s.classes = *classes;
            if (views) s.views = *views;
            if (actions) s.actions = *actions;
            PyDataset out;
            out.source = d.source;
            py::gil_scoped_release release;
            out.data = SelectDataset(d.data, s, d.source);
            return out;
          },
          py::kw_only(), py::arg("classes") = py::none(), py::arg("views") = py::none(),
          py::arg("actions") = py::none(),
          "The frames of some grasp classes (names), view azimuths (degrees) and actions (indices within\n"
          "their class), in their order; None keeps every value. Labels, class_names and the objects of the\n"
          "actions kept are those of this data set; a value it lacks is a ValueError.");

  m.def(
      "generate",
      [](std::optional<std::vector<std::string>> classes, std::optional<std::vector<double>> views,
         std::optional<std::vector<double>> elevations, std::optional<int> actions, std::optional<int> frames,
         std::optional<std::pair<int, int>> size, std::optional<uint64_t> seed, const std::string& dataset,
         std::optional<std::string> hand, int threads, std::optional<double> noise_deg,
         std::optional<int> supersample, bool render_object, std::optional<std::filesystem::path> grasp_table,
         bool progress) {
        // As `grasptune generate`: the named data set, every argument given
        // taking the place of its value.
        GenerateOptions o = DatasetPreset(dataset);
        if (classes) o.classes = *classes;
        if (views) o.azimuths_deg = *views;
        if (elevations) o.elevations_deg = *elevations;
        if (actions) o.actions = *actions;
        if (frames) o.action.frames = *frames;
        if (size) std::tie(o.render.width, o.render.height) = *size;
        if (seed) o.seed = *seed;
        if (hand) o.hand_path = *hand;
        o.threads = threads;
        if (noise_deg) o.action.sensor_noise_deg = *noise_deg;
        if (supersample) o.render.supersample = *supersample;
        if (render_object) o.render_object = true;
        if (grasp_table) {
          // A missing or unreadable file is an OSError, a malformed one a ValueError.
          const std::string text = OnFile(*grasp_table, true, [&] { return ReadFile(*grasp_table, "grasp table"); });
          o.grasp_table = std::make_shared<const GraspTable>(
              MergeGraspTables(BuiltinGraspTable(), ParseGraspTable(text, grasp_table->string())));
        }
        std::string why;
        if (!o.IsValid(&why)) Fail("generate: {}", why);
        const long total = long(o.classes.size()) * o.actions * o.action.frames *
                           long(o.azimuths_deg.size() * o.elevations_deg.size());
        PyDataset out;
        out.source = "<generated>";
        {
          py::gil_scoped_release release;
          Progress bar("generate", total, progress);
          out.data = GenerateDataset(o, nullptr, bar.callback());
          bar.Finish();
        }
        return out;
      },
      py::kw_only(), py::arg("classes") = py::none(), py::arg("views") = py::none(),
      py::arg("elevations") = py::none(), py::arg("actions") = py::none(), py::arg("frames") = py::none(),
      py::arg("size") = py::none(), py::arg("seed") = py::none(), py::arg("dataset") = "paper",
      py::arg("hand") = py::none(), py::arg("threads") = 0, py::arg("noise_deg") = py::none(),
      py::arg("supersample") = py::none(), py::arg("render_object") = false, py::arg("grasp_table") = py::none(),
      py::arg("progress") = true,
      "The synthetic data set, as `grasptune generate` (arguments left out take the data set's values);\n"
      "grasp_table: a JSON grasp table (as --grasp-table) whose classes add to or replace the built-in ones.");

  m.def(
      "save_dataset",
      [](const PyDataset& d, const std::filesystem::path& path) {
        py::gil_scoped_release release;
        OnFile(path, false, [&] { WriteDataset(path, d.data); });
      },
      py::arg("dataset"), py::arg("path"), "Writes the data set as the command line's HDF5 file (atomically).");
  m.def(
      "load_dataset",
      [](const std::filesystem::path& path) {
        PyDataset out;
        out.source = path.string();
        py::gil_scoped_release release;
        out.data = OnFile(path, true, [&] { return ReadDataset(path); });
        return out;
      },
      py::arg("path"), "Reads an HDF5 data set written by `grasptune generate` or save_dataset.");
}

}  // namespace grasptune::python
