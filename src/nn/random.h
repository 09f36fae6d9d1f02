#pragma once
// Portable random draws from an explicit engine. std::uniform_real_distribution
// and std::normal_distribution differ between standard libraries, so models
// trained from the same seed would differ across platforms; these do not.
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include "util/random_bits.h"

namespace grasptune {

// Uniform in [0, 1) with 53 random bits.
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}
// Standard normal by Box-Muller (one value per call; the pair's twin is dropped
// so that the stream position depends only on the number of calls).
inline double Normal(std::mt19937_64& rng) {
  double u1 = 1.0 - Uniform01(rng);  // (0, 1]
  double u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}
// Both values of one Box-Muller pair, times `scale` (the same two draws as
// Normal; the first value is Normal's times scale).
inline std::pair<double, double> ScaledNormalPair(std::mt19937_64& rng, double scale) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]
  const double t = 6.283185307179586 * Uniform01(rng);
  const double r = scale * std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(t), r * std::sin(t)};
}
// Index in [0, n).
inline int UniformIndex(std::mt19937_64& rng, int n) {
  return static_cast<int>(Uniform01(rng) * n) % n;
}
// Derives independent child seeds (restarts, shuffles) from one user seed.
// SplitMix64's stream-th output after seed (SplitMix64 adds the gamma once).
inline unsigned long long MixSeed(unsigned long long seed, unsigned long long stream) {
  return SplitMix64(seed + 0x9e3779b97f4a7c15ull * stream);
}

}  // namespace grasptune
