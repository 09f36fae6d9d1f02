#include "pose/angles.h"

#include <algorithm>

namespace grasptune {

const std::array<std::string_view, kNumAngles>& AngleNames() {
  static const std::array<std::string_view, kNumAngles> names = {
      "thumb_cmc_flex", "thumb_cmc_abd", "thumb_mcp",  "thumb_ip",
      "index_mcp",      "index_pip",     "index_abd",  "middle_mcp",
      "middle_pip",     "middle_abd",    "ring_mcp",   "ring_pip",
      "ring_abd",       "pinky_mcp",     "pinky_pip",  "pinky_abd",
  };
  return names;
}

// Ranges follow the human joint ranges of ../notes (MCP 0..90 with some
// hyperextension, PIP 0..110, abduction about +-15..20) measured from the
// model's almost flat rest pose. CMC abduction stops at 60 because beyond
// about 45 the skin of the thumb web visibly stretches.
const std::array<AngleRange, kNumAngles>& AngleLimits() {
  static const std::array<AngleRange, kNumAngles> limits = {{
      {-15, 50}, {-10, 60}, {-10, 60}, {-15, 80},  // thumb
      {-20, 90}, {0, 110}, {-15, 20},              // index
      {-20, 90}, {0, 110}, {-15, 15},              // middle
      {-20, 90}, {0, 110}, {-15, 15},              // ring
      {-20, 90}, {0, 110}, {-15, 25},              // pinky
  }};
  return limits;
}

JointAngles ClampToLimits(const JointAngles& a) {
  JointAngles out;
  const auto& lim = AngleLimits();
  for (int i = 0; i < kNumAngles; ++i) out[i] = std::clamp(a[i], lim[i].lo, lim[i].hi);
  return out;
}

bool WithinLimits(const JointAngles& a, double tol_deg) {
  const auto& lim = AngleLimits();
  for (int i = 0; i < kNumAngles; ++i) {
    // Written so that NaN counts as outside.
    if (!(a[i] >= lim[i].lo - tol_deg && a[i] <= lim[i].hi + tol_deg)) return false;
  }
  return true;
}

}  // namespace grasptune
