#pragma once
// Shared pieces of the Python bindings: how grasptune's errors become Python
// exceptions, and numpy views of C++ arrays.
#include <filesystem>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "util/error.h"
#include "util/progress.h"

namespace grasptune::python {

namespace py = pybind11;

// A file that could not be read or written: OSError in Python
// (FileNotFoundError when it does not exist). Every other grasptune::Error
// is a ValueError. The message is the command line's.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& message, bool not_found) : std::runtime_error(message), not_found_(not_found) {}
  bool not_found() const { return not_found_; }

 private:
  bool not_found_;
};

// Runs `f` (a file operation on `path`) turning its Error into FileError.
template <typename F>
auto OnFile(const std::filesystem::path& path, bool reading, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    std::error_code ec;
    throw FileError(e.what(), reading && !std::filesystem::exists(path, ec));
  }
}

// A read-only numpy view of `data` (owned by `owner`, kept alive by the view).
template <typename T>
py::array_t<T> View(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array_t<T> a(std::move(shape), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// A progress(done, total) callback for the C++ runs: the command line's
// progress bar on stderr when `show` (drawn only on a terminal, as there).
// Called from worker threads without the GIL; touches no Python object.
class Progress {
 public:
  Progress(const std::string& label, long total, bool show) : bar_(label, total, show) {}
  std::function<void(long, long)> callback() {
    return [this](long done, long) {
      std::lock_guard<std::mutex> lock(mu_);
      bar_.Tick(done - shown_);
      shown_ = done;
    };
  }
  void Finish() { bar_.Finish(); }

 private:
  ProgressBar bar_;
  std::mutex mu_;
  long shown_ = 0;
};

void BindDataset(py::module_& m);
void BindModel(py::module_& m);
void BindImage(py::module_& m);
void BindReproduce(py::module_& m);

}  // namespace grasptune::python
