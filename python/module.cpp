// The Python module `grasptune`: numpy in and out, the same files as the
// command line, long calls without the GIL.
#include "py_common.h"
#include "hand/angles.h"
#include "util/version.h"

namespace grasptune::python {

PYBIND11_MODULE(grasptune, m) {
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
}

}  // namespace grasptune::python
