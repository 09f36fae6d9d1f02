#pragma once
// Seeds derived from a base seed and a label, so that every job (a module, a
// grid point, a class's split) has its own stream that does not depend on the
// order or the thread in which jobs run.
#include <cstdint>
#include <string_view>

namespace grasptune {

// SplitMix64 finaliser: a well-mixed 64-bit value from any 64-bit input.
inline uint64_t SplitMix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

inline uint64_t DeriveSeed(uint64_t seed, std::string_view label) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a of the label
  for (unsigned char c : label) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return SplitMix64(SplitMix64(seed) ^ h);
}

}  // namespace grasptune
