#pragma once
// Integer random primitives with one definition each, so that copies cannot
// drift: the SplitMix64 finaliser (behind every derived seed) and the
// Fisher-Yates shuffle (behind the action split and mini-batch order).
#include <cstdint>
#include <utility>
#include <vector>

namespace grasptune {

// SplitMix64 (Steele, Lea, Flood 2014) applied to z: adds the golden gamma,
// then the variant-13 finaliser. A well-mixed 64-bit value from any input.
inline uint64_t SplitMix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Fisher-Yates: for i = size-1 down to 1, swaps v[i] with v[draw(i + 1)],
// where draw(k) returns a uniform index in [0, k). The draw is the caller's
// (each existing stream keeps its own rule, so its bytes do not change);
// the loop is this one. std::shuffle is not used: its algorithm differs
// between standard libraries.
template <typename T, typename Draw>
void FisherYatesShuffle(std::vector<T>& v, Draw&& draw) {
  for (size_t i = v.size(); i-- > 1;) std::swap(v[i], v[size_t(draw(uint64_t(i) + 1))]);
}

}  // namespace grasptune
