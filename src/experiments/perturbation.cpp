#include "experiments/perturbation.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "bank/seeds.h"
#include "nn/random.h"
#include "util/image.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

// Bilinear resampling: out(x, y) = in(map(x, y)), black outside.
template <typename Map>
void Resample(uint8_t* img, int w, int h, const Map& map) {
  const std::vector<uint8_t> src(img, img + size_t(w) * h);
  auto at = [&](int x, int y) -> double {
    return x < 0 || y < 0 || x >= w || y >= h ? 0.0 : double(src[size_t(y) * w + x]);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sx, sy;
      map(x + 0.5, y + 0.5, &sx, &sy);
      sx -= 0.5, sy -= 0.5;
      const double fx = std::floor(sx), fy = std::floor(sy), tx = sx - fx, ty = sy - fy;
      const int ix = int(fx), iy = int(fy);
      img[size_t(y) * w + x] = GrayLevel((1 - ty) * ((1 - tx) * at(ix, iy) + tx * at(ix + 1, iy)) +
                                     ty * ((1 - tx) * at(ix, iy + 1) + tx * at(ix + 1, iy + 1)));
    }
}

void PerturbOne(const Perturbation& p, uint8_t* img, int w, int h, uint64_t seed, size_t index) {
  const size_t pixels = size_t(w) * h;
  const double a = p.amount;
  switch (p.kind) {
    case Perturbation::Kind::kShiftX:
      Resample(img, w, h, [&](double x, double y, double* sx, double* sy) { *sx = x - a, *sy = y; });
      break;
    case Perturbation::Kind::kShiftY:
      Resample(img, w, h, [&](double x, double y, double* sx, double* sy) { *sx = x, *sy = y - a; });
      break;
    case Perturbation::Kind::kScale: {
      const double cx = w / 2.0, cy = h / 2.0;
      Resample(img, w, h, [&](double x, double y, double* sx, double* sy) {
        *sx = cx + (x - cx) / a, *sy = cy + (y - cy) / a;
      });
      break;
    }
    case Perturbation::Kind::kGain:
      for (size_t i = 0; i < pixels; ++i) img[i] = GrayLevel(img[i] * a);
      break;
    case Perturbation::Kind::kGamma:
      for (size_t i = 0; i < pixels; ++i) img[i] = GrayLevel(255.0 * std::pow(img[i] / 255.0, a));
      break;
    case Perturbation::Kind::kBackground:
      for (size_t i = 0; i < pixels; ++i)
        if (img[i] == 0) img[i] = GrayLevel(a);
      break;
    case Perturbation::Kind::kNoise: {
      std::mt19937_64 rng(DeriveSeed(seed, fmt::format("{}:{}", p.name, index)));
      for (size_t i = 0; i < pixels; ++i) img[i] = GrayLevel(img[i] + a * Normal(rng));
      break;
    }
    case Perturbation::Kind::kBlur: {
      const std::vector<uint8_t> src(img, img + pixels);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          int s = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              s += src[size_t(std::clamp(y + dy, 0, h - 1)) * w + size_t(std::clamp(x + dx, 0, w - 1))];
          img[size_t(y) * w + x] = GrayLevel(s / 9.0);
        }
      break;
    }
  }
}

}  // namespace

const std::vector<Perturbation>& RobustPerturbations() {
  using K = Perturbation::Kind;
  static const std::vector<Perturbation> list = {
      {"shift-x-3", K::kShiftX, 3},     {"shift-x-6", K::kShiftX, 6},   {"shift-y-3", K::kShiftY, 3},
      {"shift-y-6", K::kShiftY, 6},     {"scale-0.9", K::kScale, 0.9},  {"scale-0.95", K::kScale, 0.95},
      {"scale-1.1", K::kScale, 1.1},    {"gain-0.8", K::kGain, 0.8},    {"gain-1.2", K::kGain, 1.2},
      {"gamma-0.7", K::kGamma, 0.7},    {"gamma-1.5", K::kGamma, 1.5},  {"background-30", K::kBackground, 30},
      {"noise-8", K::kNoise, 8},        {"blur-3x3", K::kBlur, 3},
  };
  return list;
}

void ApplyPerturbation(const Perturbation& p, uint8_t* images, size_t n, int width, int height, uint64_t seed,
                       int threads) {
  const size_t pixels = size_t(width) * height;
  ParallelFor(long(n), threads, [&](long i) { PerturbOne(p, images + size_t(i) * pixels, width, height, seed, size_t(i)); });
}

}  // namespace grasptune
