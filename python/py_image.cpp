// grasptune.read_png: any PNG as the 8-bit gray image `grasptune estimate`
// reads, optionally fitted to a model's image size as estimate fits it.
#include <optional>
#include <utility>

#include "py_common.h"
#include "util/image.h"

namespace grasptune::python {

void BindImage(py::module_& m) {
  m.def(
      "read_png",
      [](const std::filesystem::path& path, std::optional<std::pair<int, int>> size) {
        if (size && (size->first <= 0 || size->second <= 0))
          Fail("read_png: size must be a positive (width, height), got ({}, {})", size->first, size->second);
        GrayImage g;
        {
          py::gil_scoped_release release;
          g = OnFile(path, true, [&] { return ReadPngGray(path); });
          if (size) g = FitImage(g, size->first, size->second, 0);
        }
        py::array_t<uint8_t> out({py::ssize_t(g.height), py::ssize_t(g.width)});
        std::copy(g.pixels.begin(), g.pixels.end(), out.mutable_data());
        return out;
      },
      py::arg("path"), py::kw_only(), py::arg("size") = py::none(),
      "Reads any PNG (bit depth 1-16; gray, RGB, palette, with or without alpha) as 8-bit gray (H, W)\\n"
      "uint8, as `grasptune estimate` reads it. size=(width, height), e.g. model.image_size, fits it\\n"
      "into that size keeping its aspect ratio (area averaging, black margins), as estimate does.");
}

}  // namespace grasptune::python
