#pragma once
// Which of the 16 glove angles belong to each digit (internal to grasp).
#include <vector>

#include "hand/hand_model.h"

namespace grasptune {

// Thumb: CMC flex, CMC abd, MCP, IP. Fingers: MCP, PIP, abd.
inline std::vector<int> DigitAngleIndices(Digit d) {
  if (d == Digit::kThumb) return {kThumbCmcFlex, kThumbCmcAbd, kThumbMcp, kThumbIp};
  const int base = kIndexMcp + 3 * (int(d) - 1);
  return {base, base + 1, base + 2};
}
// The distal joint that keeps flexing when a power grasp wraps the object.
inline int DistalFlexIndex(Digit d) { return d == Digit::kThumb ? int(kThumbIp) : kIndexPip + 3 * (int(d) - 1); }
inline int McpIndex(Digit d) { return d == Digit::kThumb ? int(kThumbMcp) : kIndexMcp + 3 * (int(d) - 1); }

}  // namespace grasptune
