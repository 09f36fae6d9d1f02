// RenderVariation: a camera shift, distance and roll move the hand in the
// frame as a camera would; gain, ambient and background change the gray
// levels; the plain variation is the plain render byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/error.h"
#include "../hand/hand_test_util.h"

namespace grasptune {
namespace {

JointAngles VariationPose() {
  JointAngles a;
  a << 11, 35, 15, 47, 33, 44, 3, 35, 42, 0, 36, 43, 3, 40, 48, 8;
  return a;
}

GrayImage VariedRender(const RenderVariation& v, const View& view = {0, 0}) {
  const Renderer r(TestHand(), RenderOptions{});
  return r.Render(TestHand().Pose(VariationPose()), view, nullptr, v);
}

// The silhouette (pixels brighter than `above`): centroid, RMS radius, area,
// and the orientation (degrees) of its principal axis.
struct VariedShape {
  double centre_x = 0, centre_y = 0, scale = 0, axis_deg = 0;
  int area = 0;
};

VariedShape VariedSilhouette(const GrayImage& img, int above = 20) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) > above) n += 1, sx += x, sy += y, sxx += double(x) * x, syy += double(y) * y, sxy += double(x) * y;
  VariedShape s;
  if (n == 0) return s;
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  s.centre_x = mx + 0.5;
  s.centre_y = my + 0.5;
  s.scale = std::sqrt(cxx + cyy);
  s.axis_deg = 0.5 * std::atan2(2 * cxy, cxx - cyy) * 180 / std::numbers::pi;
  s.area = int(n);
  return s;
}

TEST(RenderVariation, PlainIsThePlainRender) {
  const Renderer r(TestHand(), RenderOptions{});
  const TriangleMesh mesh = TestHand().Pose(VariationPose());
  EXPECT_TRUE(RenderVariation{}.IsPlain());
  EXPECT_EQ(r.Render(mesh, {20, 0}).pixels, r.Render(mesh, {20, 0}, nullptr, RenderVariation{}).pixels);
}

TEST(RenderVariation, ShiftMovesTheHandByThatManyPixels) {
  const VariedShape plain = VariedSilhouette(VariedRender({}));
  RenderVariation v;
  v.shift_x_px = 5;
  v.shift_y_px = -3;
  const VariedShape moved = VariedSilhouette(VariedRender(v));
  EXPECT_NEAR(moved.centre_x - plain.centre_x, 5, 0.3);
  EXPECT_NEAR(moved.centre_y - plain.centre_y, -3, 0.3);
  EXPECT_NEAR(moved.scale, plain.scale, 0.05 * plain.scale);
}

TEST(RenderVariation, DistanceScalesTheHand) {
  const VariedShape plain = VariedSilhouette(VariedRender({}));
  RenderVariation v;
  v.distance_scale = 1.1;
  const VariedShape far = VariedSilhouette(VariedRender(v));
  EXPECT_NEAR(far.scale / plain.scale, 1 / 1.1, 0.02);
  EXPECT_LT(far.area, plain.area);
}

TEST(RenderVariation, RollTurnsTheHand) {
  const double plain = VariedSilhouette(VariedRender({})).axis_deg;
  RenderVariation v;
  v.roll_deg = 12;
  const double rolled = VariedSilhouette(VariedRender(v)).axis_deg;
  // The camera turns counter-clockwise (its right towards its up), the image
  // clockwise: a larger angle with y down. Axes are lines: modulo 180.
  const double turn = std::remainder(rolled - plain, 180.0);
  EXPECT_NEAR(turn, 12, 1.5);
}

TEST(RenderVariation, BackgroundGainAndAmbient) {
  const GrayImage plain = VariedRender({});
  RenderVariation v;
  v.background = 37;
  const GrayImage gray = VariedRender(v);
  EXPECT_EQ(gray.at(0, 0), 37);
  EXPECT_EQ(gray.at(gray.width - 1, gray.height - 1), 37);
  // Uncovered pixels (0 in the plain render: a covered sample adds at least
  // the ambient share) take the level; partly covered ones blend towards it.
  for (size_t i = 0; i < plain.pixels.size(); ++i) {
    if (plain.pixels[i] == 0) ASSERT_EQ(gray.pixels[i], 37) << i;
    else ASSERT_GE(gray.pixels[i], plain.pixels[i]) << i;
  }
  // Where the surface covers the whole pixel the background does not show.
  const VariedShape f = VariedSilhouette(plain);
  const int cx = int(f.centre_x), cy = int(f.centre_y);
  ASSERT_GT(plain.at(cx, cy), 60);
  EXPECT_EQ(gray.at(cx, cy), plain.at(cx, cy));
  RenderVariation dim;
  dim.gain = 0.5;
  EXPECT_NEAR(VariedRender(dim).at(cx, cy), 0.5 * plain.at(cx, cy), 1.0);
  RenderVariation flat;
  flat.ambient = 1;  // no diffuse term: every covered pixel is white
  EXPECT_EQ(VariedRender(flat).at(cx, cy), 255);
}

TEST(RenderVariation, BadValuesAreErrors) {
  auto why = [](RenderVariation v) {
    std::string e;
    EXPECT_FALSE(v.IsValid(&e));
    EXPECT_THROW(VariedRender(v), Error);
    return e;
  };
  RenderVariation v;
  v.distance_scale = 0;
  EXPECT_NE(why(v).find("distance scale"), std::string::npos);
  v = {};
  v.shift_x_px = NAN;
  EXPECT_NE(why(v).find("shift"), std::string::npos);
  v = {};
  v.background = 256;
  EXPECT_NE(why(v).find("background"), std::string::npos);
  v = {};
  v.gain = -1;
  EXPECT_NE(why(v).find("gain"), std::string::npos);
  v = {};
  v.roll_deg = INFINITY;
  EXPECT_NE(why(v).find("roll"), std::string::npos);
}

}  // namespace
}  // namespace grasptune
