#include "features/photometric_augmentation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "nn/random.h"
#include "util/image.h"

namespace grasptune {
namespace {

// Separable Gaussian blur, the frame's edge pixels repeated outside it.
void GaussianBlur(std::vector<double>& img, int w, int h, double sigma) {
  const int r = int(std::ceil(3 * sigma));
  std::vector<double> k(size_t(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  std::vector<double> tmp(img.size());
  // Each output is the same sum in the same order (taps -r..r) wherever it
  // lies; only the pixels within r of an edge need the clamped index, the
  // rest take the loops without it, which the compiler vectorises across x.
  for (int y = 0; y < h; ++y) {
    const double* in = img.data() + size_t(y) * w;
    double* to = tmp.data() + size_t(y) * w;
    auto clamped = [&](int x) {
      double a = 0;
      for (int i = -r; i <= r; ++i) a += k[size_t(i + r)] * in[std::clamp(x + i, 0, w - 1)];
      to[x] = a;
    };
    const int lo = std::min(r, w), hi = std::max(lo, w - r);  // [lo, hi): every tap inside
    for (int x = 0; x < lo; ++x) clamped(x);
    for (int x = lo; x < hi; ++x) to[x] = 0;
    for (int i = -r; i <= r; ++i) {
      const double ki = k[size_t(i + r)];
      for (int x = lo; x < hi; ++x) to[x] += ki * in[x + i];
    }
    for (int x = hi; x < w; ++x) clamped(x);
  }
  for (int y = 0; y < h; ++y) {
    double* to = img.data() + size_t(y) * w;
    if (y >= r && y + r < h) {
      for (int x = 0; x < w; ++x) to[x] = 0;
      for (int i = -r; i <= r; ++i) {
        const double ki = k[size_t(i + r)];
        const double* in = tmp.data() + size_t(y + i) * w;
        for (int x = 0; x < w; ++x) to[x] += ki * in[x];
      }
      continue;
    }
    for (int x = 0; x < w; ++x) {
      double a = 0;
      for (int i = -r; i <= r; ++i) a += k[size_t(i + r)] * tmp[size_t(std::clamp(y + i, 0, h - 1)) * w + x];
      to[x] = a;
    }
  }
}

}  // namespace

bool PhotometricAugmentation::IsValid(std::string* error) const {
  auto fail = [error](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  auto fraction = [](double f) { return f >= 0 && f <= 1; };
  if (!fraction(blur_fraction) || !fraction(noise_fraction) || !fraction(gain_fraction))
    return fail("augmentation: every fraction must be in [0, 1]");
  if (!(blur_sigma_min > 0 && blur_sigma_max >= blur_sigma_min && blur_sigma_max <= 5))
    return fail("augmentation: blur sigmas must satisfy 0 < min <= max <= 5 pixels");
  if (!(noise_sd_max >= 0 && noise_sd_max <= 64)) return fail("augmentation: noise sd must be in [0, 64] gray levels");
  if (!(gain_max >= 1 && gain_max <= 4)) return fail("augmentation: gain_max must be in [1, 4]");
  return true;
}

nlohmann::json PhotometricAugmentation::ToJson() const {
  if (!enabled) return {{"enabled", false}};
  return {{"enabled", true},
          {"blur_fraction", blur_fraction},
          {"blur_sigma_min", blur_sigma_min},
          {"blur_sigma_max", blur_sigma_max},
          {"noise_fraction", noise_fraction},
          {"noise_sd_max", noise_sd_max},
          {"gain_fraction", gain_fraction},
          {"gain_max", gain_max}};
}

void AugmentFrame(const PhotometricAugmentation& o, uint64_t seed, uint64_t row, const uint8_t* in, uint8_t* out,
                  int width, int height) {
  const size_t pixels = size_t(width) * height;
  if (!o.enabled) {
    std::copy_n(in, pixels, out);
    return;
  }
  // Every draw is made for every frame, used or not, so that one frame's
  // stream does not depend on which of its changes apply.
  std::mt19937_64 rng(MixSeed(seed, row));
  const bool blur = Uniform01(rng) < o.blur_fraction;
  const double sigma = Uniform(rng, o.blur_sigma_min, o.blur_sigma_max);
  const bool noise = Uniform01(rng) < o.noise_fraction;
  const double sd = Uniform(rng, 0, o.noise_sd_max);
  const bool gain = Uniform01(rng) < o.gain_fraction;
  const double g = Uniform(rng, 1, o.gain_max);
  std::vector<double> img(in, in + pixels);
  if (blur) GaussianBlur(img, width, height, sigma);
  if (blur || noise || gain)  // the camera's levels are integers before noise and gain
    for (double& v : img) v = GrayLevel(v);
  if (noise)  // both values of each Box-Muller pair: one log, sqrt and sincos per two pixels
    for (size_t i = 0; i < pixels; i += 2) {
      const auto [a, b] = ScaledNormalPair(rng, sd);
      img[i] = GrayLevel(img[i] + a);
      if (i + 1 < pixels) img[i + 1] = GrayLevel(img[i + 1] + b);
    }
  for (size_t i = 0; i < pixels; ++i) out[i] = GrayLevel(gain ? img[i] * g : img[i]);
}

}  // namespace grasptune
