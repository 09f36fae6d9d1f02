#pragma once
// The WebXR Hand Input joint names and the chain they imply (internal to the
// hand module). Files such as the default hand store no bone hierarchy, so
// the parent of every joint is rebuilt from these names.
#include <array>
#include <string>
#include <string_view>

namespace grasptune {

inline constexpr int kNumWebXrJoints = 25;
inline constexpr std::array<std::string_view, 5> kDigitPrefixes = {
    "thumb", "index-finger", "middle-finger", "ring-finger", "pinky-finger"};

// All 25 names, wrist first, then each digit's chain from base to tip.
const std::array<std::string, kNumWebXrJoints>& WebXrJointNames();
// Parent name along the chain wrist -> metacarpal -> proximal ->
// intermediate -> distal -> tip ("" for the wrist).
std::string WebXrParentName(const std::string& name);

}  // namespace grasptune
