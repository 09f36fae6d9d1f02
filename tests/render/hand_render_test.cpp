// Renders of the default hand: golden images per paper viewpoint, framing,
// orientation. GRASPTUNE_UPDATE_GOLDEN=1 rewrites tests/render/golden/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/error.h"
#include "../hand/hand_test_util.h"
#include "test_paths.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

// A fixed flexed posture: the whole-hand ball grasp of the hand-model notes.
JointAngles Flexed() {
  JointAngles a;
  a << 11, 35, 15, 47, 33, 44, 3, 35, 42, 0, 36, 43, 3, 40, 48, 8;
  return a;
}

// A tight fist: digits at or near their flexion limits, the widest posture
// in the side views (the fingers curl out of the palm plane).
JointAngles Fist() {
  JointAngles a;
  a << 45, 20, 50, 60, 90, 100, 0, 90, 100, 0, 90, 100, 0, 90, 100, 0;
  return a;
}

const double kPaperAzimuths[] = {-80, -60, -40, -20, 0, 20, 40, 60, 80};

fs::path GoldenPath(const std::string& pose, double azimuth) {
  return fs::path(GRASPTUNE_SOURCE_DIR) / "tests/render/golden" /
         fmt::format("{}_az{:+04d}.png", pose, int(azimuth));
}

bool UpdateGolden() {
  const char* v = std::getenv("GRASPTUNE_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

struct Diff {
  double mean_abs = 0;
  double share_over_16 = 0;
};

Diff Compare(const GrayImage& a, const GrayImage& b) {
  Diff d;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    int e = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    d.mean_abs += e;
    d.share_over_16 += e > 16;
  }
  d.mean_abs /= double(a.pixels.size());
  d.share_over_16 /= double(a.pixels.size());
  return d;
}

// Tolerant comparison: small changes in skinning, normals or float
// contraction move edge pixels by a few levels, not the picture.
void CheckGolden(const std::string& pose, const JointAngles& angles) {
  Renderer r(TestHand(), RenderOptions{});
  TriangleMesh mesh = TestHand().Pose(angles);
  for (double az : kPaperAzimuths) {
    GrayImage img = r.Render(mesh, {az, 0});
    fs::path p = GoldenPath(pose, az);
    if (UpdateGolden()) {
      WritePng(p, img);
      continue;
    }
    ASSERT_TRUE(fs::exists(p)) << p << " missing: run with GRASPTUNE_UPDATE_GOLDEN=1";
    GrayImage golden = ReadPngGray(p);
    ASSERT_EQ(golden.width, img.width) << p;
    ASSERT_EQ(golden.height, img.height) << p;
    Diff d = Compare(img, golden);
    EXPECT_LT(d.mean_abs, 1.0) << p;
    EXPECT_LT(d.share_over_16, 0.01) << p;
  }
}

TEST(HandRender, GoldenRestPose) { CheckGolden("rest", JointAngles::Zero()); }
TEST(HandRender, GoldenFlexedPose) { CheckGolden("flexed", Flexed()); }

TEST(HandRender, GoldenComparisonDetectsAChangedPose) {
  // The tolerance must not hide a posture change of a few degrees.
  if (UpdateGolden()) GTEST_SKIP();
  Renderer r(TestHand(), RenderOptions{});
  JointAngles a = Flexed();
  a[kIndexMcp] += 12;
  a[kIndexPip] += 12;
  GrayImage golden = ReadPngGray(GoldenPath("flexed", 40));
  Diff d = Compare(r.Render(TestHand().Pose(a), {40, 0}), golden);
  EXPECT_TRUE(d.mean_abs >= 1.0 || d.share_over_16 >= 0.01) << d.mean_abs << " " << d.share_over_16;
}

TEST(HandRender, HandStaysInsideTheFrame) {
  Renderer r(TestHand(), RenderOptions{});
  for (const JointAngles& a : {JointAngles(JointAngles::Zero()), Flexed(), Fist()}) {
    TriangleMesh mesh = TestHand().Pose(a);
    for (double el : {-30.0, 0.0, 30.0})
      for (double az : kPaperAzimuths) {
        GrayImage img = r.Render(mesh, {az, el});
        int border = 0, lit = 0;
        for (int x = 0; x < img.width; ++x) border += img.at(x, 0) + img.at(x, img.height - 1);
        for (int y = 0; y < img.height; ++y) border += img.at(0, y) + img.at(img.width - 1, y);
        for (uint8_t v : img.pixels) lit += v > 0;
        EXPECT_EQ(border, 0) << "az " << az << " el " << el;
        EXPECT_GT(lit, int(0.08 * img.pixels.size())) << "az " << az << " el " << el;
      }
  }
}

TEST(HandRender, UprightWellFramedAndThumbOnTheThumbSide) {
  const HandModel& hand = TestHand();
  Renderer r(hand, RenderOptions{});
  TriangleMesh rest = hand.Pose(JointAngles::Zero());
  GrayImage img = r.Render(rest, {0, 0});
  // The open hand spans most of the frame height.
  int top = img.height, bottom = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)) top = std::min(top, y), bottom = std::max(bottom, y);
  EXPECT_GT(bottom - top, int(0.7 * img.height));

  Camera c = r.CameraFor({0, 0});
  auto pad = [&](Digit d) { return Eigen::Vector3f(rest.positions.col(hand.PadVertex(d))); };
  Eigen::Vector2f middle = c.Project(pad(Digit::kMiddle));
  Eigen::Vector2f palm = c.Project(hand.palm_center());
  EXPECT_LT(middle.y(), palm.y() - 20);         // fingertips up
  EXPECT_NEAR(middle.x(), palm.x(), 8);         // finger axis vertical
  EXPECT_GT(c.Project(pad(Digit::kThumb)).x(), palm.x() + 10);  // right hand, palm view
  EXPECT_LT(c.Project(pad(Digit::kPinky)).x(), palm.x());
  // Azimuth 0 looks at the palm: the palm centre is nearer than the back.
  EXPECT_GT(c.back.dot(hand.palm_normal()), 0.99f);
  // Positive azimuth swings the camera to the thumb side.
  EXPECT_LT(r.CameraFor({60, 0}).Depth(pad(Digit::kThumb)), c.Depth(pad(Digit::kThumb)) - 0.02f);
  EXPECT_GT(r.CameraFor({-60, 0}).Depth(pad(Digit::kThumb)), c.Depth(pad(Digit::kThumb)) + 0.02f);
}

TEST(HandRender, BackFaceCullingIsInvisibleOnTheClosedHand) {
  // Culling is only a speed-up if the skinned mesh is closed and wound
  // outwards: then every back face is hidden behind a front face anyway.
  RenderOptions two_sided;
  two_sided.cull_backfaces = false;
  Renderer culled(TestHand(), RenderOptions{}), full(TestHand(), two_sided);
  for (const JointAngles& a : {JointAngles(JointAngles::Zero()), Fist()}) {
    TriangleMesh mesh = TestHand().Pose(a);
    for (double az : {-80.0, 0.0, 40.0}) {
      GrayImage x = culled.Render(mesh, {az, 20}), y = full.Render(mesh, {az, 20});
      EXPECT_LT(Compare(x, y).mean_abs, 0.05) << "az " << az;
    }
  }
}

TEST(HandRender, CameraIsFixedPerViewWhateverThePose) {
  // The camera comes from the rest hand: posing must not re-centre it, so an
  // unmoved part (the forearm stub) renders identically.
  Renderer r(TestHand(), RenderOptions{});
  GrayImage a = r.Render(TestHand().Pose(JointAngles::Zero()), {20, 0});
  GrayImage b = r.Render(TestHand().Pose(Fist()), {20, 0});
  int bottom_rows_equal = 0;
  for (int y = a.height - 20; y < a.height; ++y) {
    bool same = true;
    for (int x = 0; x < a.width; ++x) same &= a.at(x, y) == b.at(x, y);
    bottom_rows_equal += same;
  }
  EXPECT_EQ(bottom_rows_equal, 20);
}

}  // namespace
}  // namespace grasptune
