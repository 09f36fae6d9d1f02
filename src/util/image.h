#pragma once
// 8-bit gray (or RGB) raster, row-major, and PNG input/output.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace grasptune {

// A computed gray level, rounded to the nearest (halves away from zero) and
// clamped to 0..255: the value of clamp(std::lround(v), 0, 255), inline,
// because glibc's lround is an out-of-line call per pixel that the loops of
// the augmentation and the perturbations cannot vectorise. NaN and values
// lround cannot represent (>= 2^63) give 0, as lround's LONG_MIN clamped.
inline uint8_t GrayLevel(double v) {
  if (!(v >= 0.5) || v >= 9223372036854775808.0) return 0;
  if (v >= 254.5) return 255;
  const int whole = int(v);  // v in [0.5, 254.5): truncation is the floor
  return uint8_t(whole + (v - whole >= 0.5 ? 1 : 0));  // v - whole is exact
}
// The same for a float (std::lround of the float, clamped), for every v
// below 2^31 and NaN.
inline uint8_t GrayLevel(float v) {
  if (!(v >= 0.5f)) return 0;
  if (v >= 254.5f) return 255;
  const int whole = int(v);
  return uint8_t(whole + (v - float(whole) >= 0.5f ? 1 : 0));
}

struct GrayImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // height * width, row-major, top row first

  GrayImage() = default;
  GrayImage(int w, int h, uint8_t fill = 0) : width(w), height(h), pixels(size_t(w) * h, fill) {}
  uint8_t& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  uint8_t at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // height * width * 3

  RgbImage() = default;
  RgbImage(int w, int h, uint8_t fill = 0) : width(w), height(h), pixels(size_t(w) * h * 3, fill) {}
  uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * 3]; }
  // Copies a gray image into this one with its top-left corner at (x0, y0).
  void Paste(const GrayImage& g, int x0, int y0);
  void Paste(const RgbImage& g, int x0, int y0);
};

// Atomic writes (temporary name, then rename). Throw Error on failure.
void WritePng(const std::filesystem::path& path, const GrayImage& image);
void WritePng(const std::filesystem::path& path, const RgbImage& image);
// Reads any PNG (bit depth 1 to 16; gray, gray + alpha, RGB, RGBA or
// palette, with or without a tRNS transparency chunk; interlaced or not) and
// converts it to 8-bit gray without colour management: 16-bit samples are
// scaled to 8 bits (rounded), gray = (77 R + 150 G + 29 B + 128) / 256 (the
// integer Rec. 601 luma; a gray pixel keeps its value), and transparency is
// composited onto black, the renderer's background: gray * alpha / 255,
// rounded. Throws Error naming the file when it is not a readable PNG or is
// larger than 16384 pixels on a side.
GrayImage ReadPngGray(const std::filesystem::path& path);

// `image` fitted into width x height keeping its aspect ratio: scaled by
// s = min(width / w, height / h) with area averaging (each output pixel the
// mean of the input area it covers, weighted by overlap), centred, and the
// margins filled with `background`. An image already of that size comes back
// unchanged. Throws Error for an empty image or size.
GrayImage FitImage(const GrayImage& image, int width, int height, uint8_t background = 0);

}  // namespace grasptune
