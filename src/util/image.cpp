#include "util/image.h"

#include <png.h>

#include <algorithm>
#include <cstring>

#include "util/atomic_file.h"
#include "util/error.h"

namespace grasptune {
namespace fs = std::filesystem;

void RgbImage::Paste(const GrayImage& g, int x0, int y0) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      int X = x0 + x, Y = y0 + y;
      if (X < 0 || Y < 0 || X >= width || Y >= height) continue;
      uint8_t v = g.at(x, y);
      uint8_t* p = at(X, Y);
      p[0] = p[1] = p[2] = v;
    }
}

void RgbImage::Paste(const RgbImage& g, int x0, int y0) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      int X = x0 + x, Y = y0 + y;
      if (X < 0 || Y < 0 || X >= width || Y >= height) continue;
      std::memcpy(at(X, Y), &g.pixels[(size_t(y) * g.width + x) * 3], 3);
    }
}

namespace {
void WritePngRaw(const fs::path& path, int w, int h, png_uint_32 format, const uint8_t* data) {
  if (w <= 0 || h <= 0) Fail("cannot write PNG '{}': empty image {}x{}", path.string(), w, h);
  CheckWritable(path, "PNG file");
  AtomicFile file(path);
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = format;
  if (!png_image_write_to_file(&img, file.temp_path().c_str(), 0, data, 0, nullptr))
    Fail("cannot write PNG '{}': {}", path.string(), img.message);
  file.Commit();
}
}  // namespace

void WritePng(const fs::path& path, const GrayImage& image) {
  WritePngRaw(path, image.width, image.height, PNG_FORMAT_GRAY, image.pixels.data());
}
void WritePng(const fs::path& path, const RgbImage& image) {
  WritePngRaw(path, image.width, image.height, PNG_FORMAT_RGB, image.pixels.data());
}

GrayImage ReadPngGray(const fs::path& path) {
  std::string bytes = ReadFile(path, "image");
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()))
    Fail("image '{}' is not a readable PNG: {}", path.string(), img.message);
  img.format = PNG_FORMAT_GRAY;
  GrayImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr)) {
    std::string msg = img.message;
    png_image_free(&img);
    Fail("image '{}' is a corrupt PNG: {}", path.string(), msg);
  }
  return out;
}

}  // namespace grasptune
