#include "pose/angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace grasptune {
namespace {

TEST(Angles, NamesAreUniqueSnakeCaseInIndexOrder) {
  std::set<std::string_view> seen;
  for (std::string_view n : AngleNames()) {
    EXPECT_TRUE(seen.insert(n).second) << n;
    for (char c : n) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << n;
  }
  EXPECT_EQ(AngleNames()[kThumbCmcFlex], "thumb_cmc_flex");
  EXPECT_EQ(AngleNames()[kIndexPip], "index_pip");
  EXPECT_EQ(AngleNames()[kRingAbd], "ring_abd");
  EXPECT_EQ(AngleNames()[kPinkyAbd], "pinky_abd");
}

TEST(Angles, LimitsContainRestPoseAndMatchTable) {
  for (const AngleRange& r : AngleLimits()) {
    EXPECT_LT(r.lo, 0.0 + 1e-12);
    EXPECT_GT(r.hi, 0.0);
  }
  EXPECT_EQ(AngleLimits()[kIndexPip].lo, 0);
  EXPECT_EQ(AngleLimits()[kIndexPip].hi, 110);
  EXPECT_EQ(AngleLimits()[kMiddleMcp].hi, 90);
  EXPECT_EQ(AngleLimits()[kThumbCmcAbd].hi, 60);
  EXPECT_EQ(AngleLimits()[kPinkyAbd].hi, 25);
}

TEST(Angles, ClampMovesOnlyOutOfRangeValues) {
  JointAngles a = JointAngles::Constant(500);
  a[kIndexMcp] = 45;
  a[kMiddleAbd] = -100;
  EXPECT_FALSE(WithinLimits(a));
  const JointAngles c = ClampToLimits(a);
  EXPECT_TRUE(WithinLimits(c));
  EXPECT_EQ(c[kIndexMcp], 45);
  EXPECT_EQ(c[kMiddleAbd], AngleLimits()[kMiddleAbd].lo);
  EXPECT_EQ(c[kIndexPip], AngleLimits()[kIndexPip].hi);
  EXPECT_TRUE(WithinLimits(JointAngles::Zero()));
}

TEST(Angles, NanIsOutsideLimits) {
  JointAngles a = JointAngles::Zero();
  a[kThumbIp] = std::nan("");
  EXPECT_FALSE(WithinLimits(a));
}

}  // namespace
}  // namespace grasptune
