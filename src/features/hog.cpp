#include "features/hog.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "util/error.h"

namespace grasptune {
namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kClip = 0.2f, kEps = 1e-6f;

void L2Normalise(float* v, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += double(v[i]) * v[i];
  const float k = float(1.0 / std::sqrt(s + double(kEps) * kEps));
  for (int i = 0; i < n; ++i) v[i] *= k;
}
}  // namespace

bool HogOptions::IsValid(int height, int width, std::string* error) const {
  auto bad = [error](std::string m) {
    if (error) *error = std::move(m);
    return false;
  };
  if (bins < 2 || bins > 180) return bad(fmt::format("HOG bins must be in 2..180 (got {})", bins));
  if (cell < 2) return bad(fmt::format("HOG cell size must be >= 2 pixels (got {})", cell));
  if (block < 1) return bad(fmt::format("HOG block size must be >= 1 cell (got {})", block));
  if (height / cell < block || width / cell < block)
    return bad(fmt::format("HOG blocks of {}x{} cells of {} px do not fit a {}x{} image", block, block, cell,
                           width, height));
  return true;
}

HogDescriptor::HogDescriptor(int height, int width, HogOptions options)
    : height_(height), width_(width), options_(options) {
  std::string why;
  if (!options.IsValid(height, width, &why)) Fail("{}", why);
}

int HogDescriptor::dim() const {
  const int b = options_.block;
  return (cells_y() - b + 1) * (cells_x() - b + 1) * b * b * options_.bins;
}

void HogDescriptor::Compute(const float* image, float* out) const {
  const int bins = options_.bins, cell = options_.cell, nb = options_.block;
  const int cy = cells_y(), cx = cells_x();
  std::vector<float> hist(size_t(cy) * cx * bins, 0.0f);
  const float bin_width = kPi / float(bins);
  for (int y = 0; y < cy * cell; ++y) {
    for (int x = 0; x < cx * cell; ++x) {
      // Centred differences; one-sided at the image border.
      const float* p = image + size_t(y) * width_ + x;
      const float gx = (x + 1 < width_ ? p[1] : p[0]) - (x > 0 ? p[-1] : p[0]);
      const float gy = (y + 1 < height_ ? p[width_] : p[0]) - (y > 0 ? p[-width_] : p[0]);
      const float mag = std::sqrt(gx * gx + gy * gy);
      if (mag == 0) continue;
      float angle = std::atan2(gy, gx);  // -pi..pi
      if (angle < 0) angle += kPi;        // unsigned: 0..pi
      if (angle >= kPi) angle -= kPi;
      // Bin centres at (i + 0.5) * bin_width; split the vote between the two nearest.
      const float pos = angle / bin_width - 0.5f;
      const int lo = int(std::floor(pos));
      const float frac = pos - float(lo);
      const int b0 = (lo + bins) % bins, b1 = (lo + 1) % bins;
      float* h = hist.data() + (size_t(y / cell) * cx + x / cell) * bins;
      h[b0] += mag * (1 - frac);
      h[b1] += mag * frac;
    }
  }
  const int block_len = nb * nb * bins;
  float* o = out;
  for (int by = 0; by + nb <= cy; ++by) {
    for (int bx = 0; bx + nb <= cx; ++bx) {
      for (int j = 0; j < nb; ++j)
        for (int i = 0; i < nb; ++i) {
          const float* h = hist.data() + (size_t(by + j) * cx + (bx + i)) * bins;
          std::copy(h, h + bins, o + (j * nb + i) * bins);
        }
      L2Normalise(o, block_len);  // L2-Hys
      for (int k = 0; k < block_len; ++k) o[k] = std::min(o[k], kClip);
      L2Normalise(o, block_len);
      o += block_len;
    }
  }
}

}  // namespace grasptune
