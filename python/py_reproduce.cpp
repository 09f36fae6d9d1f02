// grasptune.reproduce: Reproduce (reproduce/reproduce.h), the same files as
// `grasptune reproduce`, the results as a dict.
#include <optional>

#include "py_common.h"
#include "reproduce/reproduce.h"
#include "util/json_text.h"

namespace grasptune::python {
namespace {

const char* KindName(ReproduceEvent::Kind k) {
  switch (k) {
    case ReproduceEvent::Kind::kGenerating: return "generating";
    case ReproduceEvent::Kind::kDataset: return "dataset";
    case ReproduceEvent::Kind::kStatus: return "status";
    case ReproduceEvent::Kind::kRepeatDone: return "repeat_done";
    case ReproduceEvent::Kind::kWarning: return "warning";
  }
  return "status";
}

}  // namespace

void BindReproduce(py::module_& m) {
  m.def(
      "reproduce",
      [](const std::filesystem::path& out, const std::filesystem::path& cache, std::optional<std::vector<std::string>> datasets,
         std::optional<std::vector<std::string>> methods, std::vector<std::string> presets,
         std::optional<std::vector<std::string>> experiments, std::optional<std::vector<double>> views,
         std::tuple<int, int, int> split, uint64_t seed, int repeats, int actions, int frames, int components,
         const std::string& features, std::optional<std::string> hand, std::optional<std::string> grasp_table,
         const std::string& scatter, int threads, bool quick, bool fresh, bool robust, py::object progress) {
        ReproduceOptions o;
        o.out = out.string();
        o.cache = cache.string();
        if (datasets) o.datasets = *datasets;
        if (methods) o.methods = *methods;
        o.presets = presets;
        if (experiments) o.experiments = *experiments;
        if (views) o.views = *views;
        std::tie(o.split_train, o.split_validation, o.split_test) = split;
        o.seed = seed;
        o.repeats = repeats;
        o.actions = actions;
        o.frames = frames;
        o.components = components;
        o.features = features;
        o.hand = hand.value_or("");
        o.grasp_table = grasp_table.value_or("");
        o.scatter = scatter;
        o.threads = threads;
        o.quick = quick;
        o.fresh = fresh;
        o.robust = robust;
        // Events reach `progress(kind, text, done, total)` with the GIL held;
        // Ctrl-C (or an exception of the callback) cancels the run at its
        // next step, keeping the finished runs in the cache.
        std::optional<py::error_already_set> raised;
        auto report = [&](const ReproduceEvent& e) {
          if (progress.is_none()) return;
          py::gil_scoped_acquire acquire;
          if (raised) return;
          try {
            progress(KindName(e.kind), e.text, e.done, e.total);
          } catch (py::error_already_set& err) {
            raised = std::move(err);
          }
        };
        auto cancelled = [&] {
          py::gil_scoped_acquire acquire;
          if (!raised && PyErr_CheckSignals() != 0) raised.emplace();
          return raised.has_value();
        };
        std::string results;
        try {
          py::gil_scoped_release release;
          results = DumpJson(Reproduce(o, report, cancelled).results);
        } catch (const ReproduceCancelled&) {
          if (raised) throw std::move(*raised);
          throw;
        }
        return py::module_::import("json").attr("loads")(results);
      },
      py::arg("out") = "out", py::kw_only(), py::arg("cache") = "cache", py::arg("datasets") = py::none(),
      py::arg("methods") = py::none(), py::arg("presets") = std::vector<std::string>{"best", "paper"},
      py::arg("experiments") = py::none(), py::arg("views") = py::none(),
      py::arg("split") = std::tuple<int, int, int>{5, 5, 10}, py::arg("seed") = 1, py::arg("repeats") = 5,
      py::arg("actions") = 0, py::arg("frames") = 0, py::arg("components") = 0, py::arg("features") = "pca",
      py::arg("hand") = py::none(), py::arg("grasp_table") = py::none(), py::arg("scatter") = "synergy",
      py::arg("threads") = 0, py::arg("quick") = false, py::arg("fresh") = false, py::arg("robust") = true,
      py::arg("progress") = py::none(),
      "Runs the paper's experiments as `grasptune reproduce` does, option for option, writing the same\n"
      "files into `out` (results.json, one predictions CSV per run, report.md and its pictures) and\n"
      "keeping data sets and finished runs in `cache`. Returns what results.json holds, as a dict.\n"
      "progress(kind, text, done, total), if given, receives 'generating', 'dataset', 'status',\n"
      "'repeat_done' and 'warning' events; KeyboardInterrupt or an exception it raises cancels the\n"
      "run after the current step (finished runs stay cached).");
}

}  // namespace grasptune::python
