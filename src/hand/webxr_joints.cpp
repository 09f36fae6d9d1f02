#include "hand/webxr_joints.h"

#include <vector>

namespace grasptune {
namespace {

// Segments of a digit from base to tip; the thumb has no intermediate phalanx.
std::vector<std::string> Chain(int digit) {
  if (digit == 0) return {"metacarpal", "phalanx-proximal", "phalanx-distal", "tip"};
  return {"metacarpal", "phalanx-proximal", "phalanx-intermediate", "phalanx-distal", "tip"};
}

}  // namespace

const std::array<std::string, kNumWebXrJoints>& WebXrJointNames() {
  static const std::array<std::string, kNumWebXrJoints> names = [] {
    std::array<std::string, kNumWebXrJoints> n;
    int k = 0;
    n[k++] = "wrist";
    for (int d = 0; d < 5; ++d)
      for (const std::string& seg : Chain(d)) n[k++] = std::string(kDigitPrefixes[d]) + "-" + seg;
    return n;
  }();
  return names;
}

std::string WebXrParentName(const std::string& name) {
  for (int d = 0; d < 5; ++d) {
    const std::string prefix = std::string(kDigitPrefixes[d]) + "-";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::vector<std::string> chain = Chain(d);
    const std::string seg = name.substr(prefix.size());
    for (size_t i = 0; i < chain.size(); ++i) {
      if (chain[i] != seg) continue;
      return i == 0 ? "wrist" : prefix + chain[i - 1];
    }
  }
  return "";
}

}  // namespace grasptune
