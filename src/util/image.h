#pragma once
// 8-bit gray (or RGB) raster, row-major, and PNG input/output.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace grasptune {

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
// Reads any PNG and converts it to 8-bit gray. Throws Error naming the file.
GrayImage ReadPngGray(const std::filesystem::path& path);

}  // namespace grasptune
