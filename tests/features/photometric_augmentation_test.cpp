// Photometric augmentation of training frames: disabled it copies; the same
// (seed, row) gives the same bytes and other rows other draws; a blur keeps
// the frame's total level and lowers its detail, a gain only brightens, noise
// keeps the mean and stays within its bound, uncorrelated between
// neighbours; bad options are refused by name.
#include "features/photometric_augmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "nn/random.h"

namespace grasptune {
namespace augmentation_test {

constexpr int kW = 40, kH = 50;

// A bright disc with a gradient on black (pixels away from the border).
std::vector<uint8_t> Frame() {
  std::vector<uint8_t> f(size_t(kW) * kH, 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double dx = x - 20, dy = y - 25;
      if (dx * dx + dy * dy < 12 * 12) f[size_t(y) * kW + x] = uint8_t(120 + 4 * x);
    }
  return f;
}

double Sum(const std::vector<uint8_t>& f) {
  double s = 0;
  for (uint8_t v : f) s += v;
  return s;
}

// Sum of squared differences of horizontal neighbours: the frame's detail.
double Detail(const std::vector<uint8_t>& f) {
  double s = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 1; x < kW; ++x) {
      const double d = double(f[size_t(y) * kW + x]) - f[size_t(y) * kW + x - 1];
      s += d * d;
    }
  return s;
}

PhotometricAugmentation Only(double blur, double noise, double gain) {
  PhotometricAugmentation o;
  o.enabled = true;
  o.blur_fraction = blur;
  o.noise_fraction = noise;
  o.gain_fraction = gain;
  return o;
}

std::vector<uint8_t> Augmented(const PhotometricAugmentation& o, uint64_t seed, uint64_t row) {
  const std::vector<uint8_t> in = Frame();
  std::vector<uint8_t> out(in.size());
  AugmentFrame(o, seed, row, in.data(), out.data(), kW, kH);
  return out;
}

// The augmentation as first written: the blur's taps clamped at every pixel
// and std::lround per level (the noise as it is now). The fast path must give these very bytes (the
// frames feed the PCA and every module).
uint8_t ReferenceLevel(double v) { return uint8_t(std::clamp(std::lround(v), 0L, 255L)); }

void ReferenceBlur(std::vector<double>& img, int w, int h, double sigma) {
  const int r = int(std::ceil(3 * sigma));
  std::vector<double> k(size_t(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  std::vector<double> tmp(img.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double a = 0;
      for (int i = -r; i <= r; ++i) a += k[size_t(i + r)] * img[size_t(y) * w + size_t(std::clamp(x + i, 0, w - 1))];
      tmp[size_t(y) * w + x] = a;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double a = 0;
      for (int i = -r; i <= r; ++i) a += k[size_t(i + r)] * tmp[size_t(std::clamp(y + i, 0, h - 1)) * w + x];
      img[size_t(y) * w + x] = a;
    }
}

std::vector<uint8_t> ReferenceAugment(const PhotometricAugmentation& o, uint64_t seed, uint64_t row,
                                      const std::vector<uint8_t>& in, int w, int h) {
  std::mt19937_64 rng(MixSeed(seed, row));
  const bool blur = Uniform01(rng) < o.blur_fraction;
  const double sigma = Uniform(rng, o.blur_sigma_min, o.blur_sigma_max);
  const bool noise = Uniform01(rng) < o.noise_fraction;
  const double sd = Uniform(rng, 0, o.noise_sd_max);
  const bool gain = Uniform01(rng) < o.gain_fraction;
  const double g = Uniform(rng, 1, o.gain_max);
  std::vector<double> img(in.begin(), in.end());
  if (blur) ReferenceBlur(img, w, h, sigma);
  if (blur || noise || gain)
    for (double& v : img) v = ReferenceLevel(v);
  if (noise)  // both values of each Box-Muller pair
    for (size_t i = 0; i < img.size(); i += 2) {
      const double u1 = 1.0 - Uniform01(rng), t = 6.283185307179586 * Uniform01(rng);
      const double r = sd * std::sqrt(-2.0 * std::log(u1));
      img[i] = ReferenceLevel(img[i] + r * std::cos(t));
      if (i + 1 < img.size()) img[i + 1] = ReferenceLevel(img[i + 1] + r * std::sin(t));
    }
  std::vector<uint8_t> out(in.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = ReferenceLevel(gain ? img[i] * g : img[i]);
  return out;
}

TEST(PhotometricAugmentation, SameBytesAsTheClampedBlurAndLround) {
  // Frames narrower and lower than the blur's reach too (every tap clamped).
  PhotometricAugmentation o = Only(1, 0.5, 0.5);
  o.blur_sigma_min = 0.3;
  o.blur_sigma_max = 5;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{kW, kH}, {64, 48}, {7, 5}, {1, 1}, {3, 40}, {40, 2}}) {
    std::vector<uint8_t> in(size_t(w) * h);
    std::mt19937_64 fill(uint64_t(w * 1000 + h));
    for (uint8_t& v : in) v = uint8_t(fill() % 256);
    for (uint64_t row = 0; row < 40; ++row) {
      std::vector<uint8_t> out(in.size());
      AugmentFrame(o, 11, row, in.data(), out.data(), w, h);
      ASSERT_EQ(out, ReferenceAugment(o, 11, row, in, w, h)) << w << "x" << h << " row " << row;
    }
  }
}

TEST(PhotometricAugmentation, DisabledCopiesTheFrame) {
  EXPECT_EQ(Augmented(PhotometricAugmentation{}, 1, 0), Frame());
  EXPECT_EQ(Augmented(Only(0, 0, 0), 1, 0), Frame());  // enabled, nothing drawn
}

TEST(PhotometricAugmentation, SameSeedAndRowSameBytesOtherRowsOtherDraws) {
  const PhotometricAugmentation o = Only(1, 1, 1);
  EXPECT_EQ(Augmented(o, 7, 3), Augmented(o, 7, 3));
  EXPECT_NE(Augmented(o, 7, 3), Augmented(o, 7, 4));
  EXPECT_NE(Augmented(o, 7, 3), Augmented(o, 8, 3));
  // In place equals out of place.
  std::vector<uint8_t> f = Frame();
  AugmentFrame(o, 7, 3, f.data(), f.data(), kW, kH);
  EXPECT_EQ(f, Augmented(o, 7, 3));
}

TEST(PhotometricAugmentation, BlurKeepsTheLevelAndLowersTheDetail) {
  const std::vector<uint8_t> in = Frame();
  for (uint64_t row = 0; row < 5; ++row) {
    const std::vector<uint8_t> out = Augmented(Only(1, 0, 0), 1, row);
    EXPECT_NEAR(Sum(out), Sum(in), 0.01 * Sum(in)) << "row " << row;
    EXPECT_LT(Detail(out), 0.95 * Detail(in)) << "row " << row;
  }
}

TEST(PhotometricAugmentation, GainOnlyBrightensWithinItsBound) {
  const std::vector<uint8_t> in = Frame();
  bool brighter = false;
  for (uint64_t row = 0; row < 5; ++row) {
    const std::vector<uint8_t> out = Augmented(Only(0, 0, 1), 1, row);
    for (size_t i = 0; i < in.size(); ++i) {
      ASSERT_GE(out[i], in[i]);
      ASSERT_LE(out[i], std::min(255L, std::lround(in[i] * 1.25)));
      brighter = brighter || out[i] > in[i];
    }
  }
  EXPECT_TRUE(brighter);
}

TEST(PhotometricAugmentation, NoiseKeepsTheMeanOfTheHand) {
  const std::vector<uint8_t> in = Frame();
  double moved = 0;
  for (uint64_t row = 0; row < 5; ++row) {
    const std::vector<uint8_t> out = Augmented(Only(0, 1, 0), 1, row);
    double d = 0, dd = 0;
    int n = 0;
    for (size_t i = 0; i < in.size(); ++i)
      if (in[i] > 20 && in[i] < 235) d += out[i] - in[i], dd += std::abs(out[i] - in[i]), ++n;
    EXPECT_NEAR(d / n, 0.0, 1.0) << "row " << row;
    moved += dd;
  }
  EXPECT_GT(moved, 0);
}

// Noise on a flat mid-gray frame (nothing clipped): its SD within the drawn
// bound (plus the rounding's), and neighbours uncorrelated, the two values of
// each Box-Muller pair included (even x: a pair; odd x: two pairs).
TEST(PhotometricAugmentation, NoiseWithinItsBoundAndUncorrelatedBetweenNeighbours) {
  const PhotometricAugmentation o = Only(0, 1, 0);
  const std::vector<uint8_t> flat(size_t(kW) * kH, 128);
  double pair = 0, across = 0, var = 0;
  int rows_with_noise = 0;
  for (uint64_t row = 0; row < 40; ++row) {
    std::vector<uint8_t> out(flat.size());
    AugmentFrame(o, 3, row, flat.data(), out.data(), kW, kH);
    double v = 0, p = 0, a = 0;
    for (size_t i = 0; i < out.size(); ++i) v += (out[i] - 128.0) * (out[i] - 128.0);
    for (size_t i = 0; i + 1 < out.size(); i += 2) p += (out[i] - 128.0) * (out[i + 1] - 128.0);
    for (size_t i = 1; i + 1 < out.size(); i += 2) a += (out[i] - 128.0) * (out[i + 1] - 128.0);
    v /= double(out.size());
    EXPECT_LE(std::sqrt(v), o.noise_sd_max * 1.05 + 0.5) << "row " << row;
    if (v < 4) continue;  // sd drawn near 0: rounding only
    ++rows_with_noise;
    var += v, pair += p / double(out.size() / 2), across += a / double(out.size() / 2);
  }
  ASSERT_GT(rows_with_noise, 20);
  EXPECT_LT(std::abs(pair / var), 0.05);    // correlation within a pair
  EXPECT_LT(std::abs(across / var), 0.05);  // and between pairs
}

TEST(PhotometricAugmentation, BadOptionsAreRefusedByName) {
  std::string why;
  PhotometricAugmentation o = Only(1.5, 0, 0);
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("fraction"), std::string::npos);
  o = Only(1, 0, 0);
  o.blur_sigma_max = 0.1;  // below the minimum
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("blur"), std::string::npos);
  o = Only(0, 0, 1);
  o.gain_max = 0.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("gain"), std::string::npos);
  EXPECT_TRUE(Only(1, 1, 1).IsValid(&why));
}

}  // namespace augmentation_test
}  // namespace grasptune
