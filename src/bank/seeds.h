#pragma once
// Seeds derived from a base seed and a label, so that every job (a module, a
// grid point, a class's split) has its own stream that does not depend on the
// order or the thread in which jobs run.
#include <cstdint>
#include <string_view>

#include "util/random_bits.h"

namespace grasptune {

inline uint64_t DeriveSeed(uint64_t seed, std::string_view label) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a of the label
  for (unsigned char c : label) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return SplitMix64(SplitMix64(seed) ^ h);
}

}  // namespace grasptune
