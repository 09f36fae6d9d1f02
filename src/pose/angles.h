#pragma once
// The 16 glove angles (degrees). This parametrization is grasptune's choice:
// the paper's HumanGlove sensor layout is not published. Zero is the mesh's
// rest pose; see README "Joint angles" for the conventions. The pose
// vocabulary of every stage (the inference library needs it without the
// hand model), below hand/ in the data flow.
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace grasptune {

inline constexpr int kNumAngles = 16;
using JointAngles = Eigen::Matrix<double, kNumAngles, 1>;

enum AngleIndex : int {
  kThumbCmcFlex = 0, kThumbCmcAbd, kThumbMcp, kThumbIp,
  kIndexMcp, kIndexPip, kIndexAbd,
  kMiddleMcp, kMiddlePip, kMiddleAbd,
  kRingMcp, kRingPip, kRingAbd,
  kPinkyMcp, kPinkyPip, kPinkyAbd,
};

struct AngleRange {
  double lo, hi;
};

// snake_case names, in index order ("thumb_cmc_flex", ..., "pinky_abd").
const std::array<std::string_view, kNumAngles>& AngleNames();
const std::array<AngleRange, kNumAngles>& AngleLimits();
JointAngles ClampToLimits(const JointAngles& a);
bool WithinLimits(const JointAngles& a, double tol_deg = 1e-9);

}  // namespace grasptune
