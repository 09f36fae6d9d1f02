#pragma once
// Random draws built directly on the 64-bit engine output, so a seed gives the
// same actions with any standard library (std::*_distribution algorithms are
// implementation-defined).
#include <cmath>
#include <random>

namespace grasptune {

inline double Uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
inline double Uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); }
// Box-Muller, one value per call (two engine draws), no hidden state.
inline double Normal(std::mt19937_64& rng, double sd) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]: log stays finite
  const double u2 = Uniform01(rng);
  return sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace grasptune
