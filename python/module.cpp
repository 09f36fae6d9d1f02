// The Python module `grasptune`: numpy in and out, the same files as the
// command line, long calls without the GIL.
#include "py_common.h"
#include "cpu_baseline_check.h"
#include "pose/angles.h"
#include "util/version.h"

namespace grasptune::python {

PYBIND11_MODULE(grasptune, m) {
  // A CPU below the baseline: the import fails with the check's message
  // (pybind11 raises an exception from here as ImportError), and the host
  // goes on.
  if (const char* cpu = CpuBaselineFailure()) throw py::import_error(cpu);
  m.doc() = "grasptune: hand pose (16 finger joint angles) from gray images of grasping hands.";
  m.attr("__version__") = kVersion;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      PyErr_SetString(e.not_found() ? PyExc_FileNotFoundError : PyExc_OSError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  std::vector<std::string> names;
  for (auto name : AngleNames()) names.emplace_back(name);
  m.attr("joint_names") = names;
  BindDataset(m);
  BindModel(m);
  BindImage(m);
  BindReproduce(m);
}

}  // namespace grasptune::python
