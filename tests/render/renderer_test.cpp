// Known-answer tests of the renderer on synthetic meshes (no hand model).
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

#include "test_meshes.h"
#include "util/error.h"

namespace grasptune {
namespace {

using testing::Grid;
using testing::Rectangle;
using testing::Sphere;

// Camera on +z at 1 m looking at the origin, 100 x 100 pixels, 90 deg field of
// view: focal length 50 px, so x metres at depth 1 m land 50 x px from centre.
RenderOptions SquareOptions(int supersample) {
  RenderOptions o;
  o.width = 100;
  o.height = 100;
  o.fov_deg = 90;
  o.distance_m = 1;
  o.supersample = supersample;
  return o;
}

int CountNonZero(const GrayImage& img) {
  int n = 0;
  for (uint8_t v : img.pixels) n += v > 0;
  return n;
}

TEST(Renderer, CameraFacesPalmWithFingersUpAndThumbRight) {
  Renderer r(OrbitFrame{}, SquareOptions(1));  // up +y, palm +z, thumb +x
  Camera c = r.CameraFor({0, 0});
  EXPECT_NEAR((c.eye - Eigen::Vector3f(0, 0, 1)).norm(), 0, 1e-6);
  Eigen::Vector2f centre = c.Project(Eigen::Vector3f::Zero());
  EXPECT_NEAR(centre.x(), 50, 1e-4);
  EXPECT_NEAR(centre.y(), 50, 1e-4);
  Eigen::Vector2f up = c.Project(Eigen::Vector3f(0, 0.1f, 0));
  EXPECT_NEAR(up.y(), 45, 1e-4);  // towards the fingertips is up in the image
  Eigen::Vector2f thumb = c.Project(Eigen::Vector3f(0.1f, 0, 0));
  EXPECT_NEAR(thumb.x(), 55, 1e-4);  // thumb side on the right at azimuth 0

  // Positive azimuth swings the camera towards the thumb side; positive
  // elevation towards the fingertips. The distance stays fixed.
  Camera side = r.CameraFor({90, 0});
  EXPECT_NEAR((side.eye - Eigen::Vector3f(1, 0, 0)).norm(), 0, 1e-6);
  Camera high = r.CameraFor({0, 30});
  EXPECT_NEAR(high.eye.y(), 0.5, 1e-6);
  EXPECT_NEAR(high.eye.norm(), 1, 1e-6);
  EXPECT_LT(high.Project(Eigen::Vector3f(0, 0.1f, 0)).y(), 50);  // still upright
}

TEST(Renderer, SquareCoversExactlyItsProjection) {
  // +-0.2 m at 1 m: pixels 40..59 in both axes, nothing else.
  Renderer r(OrbitFrame{}, SquareOptions(3));
  GrayImage img = r.Render(Rectangle(-0.2f, -0.2f, 0.2f, 0.2f, 0), {0, 0});
  ASSERT_EQ(img.width, 100);
  ASSERT_EQ(img.height, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      bool inside = x >= 40 && x < 60 && y >= 40 && y < 60;
      if (inside)
        EXPECT_GE(img.at(x, y), 240) << x << "," << y;  // cos >= 0.96 inside
      else
        ASSERT_EQ(img.at(x, y), 0) << x << "," << y;
    }
  EXPECT_EQ(img.at(50, 50), 255);  // facing the light head on
}

TEST(Renderer, PartialCoverageGivesProportionalGray) {
  // Edges at +-0.205 m: 10.25 px from centre, so the border pixels are a
  // quarter covered: with 4 x 4 samples exactly one column of 4 is inside.
  RenderOptions o = SquareOptions(4);
  o.ambient = 1;  // constant shade 1: gray = 255 * coverage
  Renderer r(OrbitFrame{}, o);
  GrayImage img = r.Render(Rectangle(-0.205f, -0.205f, 0.205f, 0.205f, 0), {0, 0});
  EXPECT_EQ(img.at(50, 50), 255);
  EXPECT_EQ(img.at(39, 50), 64);   // 4 of 16 samples
  EXPECT_EQ(img.at(60, 50), 64);
  EXPECT_EQ(img.at(50, 39), 64);
  EXPECT_EQ(img.at(39, 39), 16);   // corner: 1 of 16
  EXPECT_EQ(img.at(38, 50), 0);
}

TEST(Renderer, SupersamplingAntiAliasesSlantedEdges) {
  auto grays = [](int ss) {
    RenderOptions o = SquareOptions(ss);
    o.ambient = 1;
    Renderer r(OrbitFrame{}, o);
    TriangleMesh tri = Rectangle(-0.3f, -0.3f, 0.3f, 0.3f, 0);
    tri.positions.col(2) << 0.1f, 0.3f, 0;  // edges at odd slopes
    tri.triangles.conservativeResize(3, 1);
    std::set<int> values;
    for (uint8_t v : r.Render(tri, {0, 0}).pixels) values.insert(v);
    return values;
  };
  EXPECT_EQ(grays(1), (std::set<int>{0, 255}));
  std::set<int> ss3 = grays(3);
  EXPECT_GT(ss3.size(), 3u);  // 0, 255 and several intermediate levels
}

TEST(Renderer, SharedEdgesLeaveNoCracks) {
  // Constant shade, ss 1: a crack would leave a 0 sample inside the grid.
  // The grid's edges pass exactly through sample centres.
  RenderOptions o = SquareOptions(1);
  o.ambient = 1;
  Renderer r(OrbitFrame{}, o);
  GrayImage img = r.Render(Grid(-0.3f, -0.3f, 0.3f, 0.3f, 0, 15), {0, 0});
  for (int y = 36; y < 64; ++y)
    for (int x = 36; x < 64; ++x) ASSERT_EQ(img.at(x, y), 255) << x << "," << y;
  EXPECT_EQ(CountNonZero(img), 30 * 30);  // each sample drawn once, none outside
}

TEST(Renderer, SphereShadingAndSilhouette) {
  // Sphere of radius 0.2 m at 1 m: silhouette radius f R / sqrt(d^2 - R^2).
  RenderOptions flat = SquareOptions(3);
  flat.ambient = 1;  // gray = 255 * coverage
  const TriangleMesh sphere = Sphere(Eigen::Vector3f::Zero(), 0.2f);
  const double radius_px = 50 * 0.2 / std::sqrt(1 - 0.04);
  const double area = 3.14159265 * radius_px * radius_px;
  double covered = 0;
  for (uint8_t v : Renderer(OrbitFrame{}, flat).Render(sphere, {0, 0}).pixels) covered += v / 255.0;
  EXPECT_NEAR(covered / area, 1.0, 0.01);  // the polygon is 0.3% short of the circle

  Renderer r(OrbitFrame{}, SquareOptions(3));
  GrayImage img = r.Render(sphere, {0, 0});
  // Brightest facing the camera, darker towards the rim, never below ambient
  // where fully covered.
  EXPECT_GE(img.at(50, 50), 250);
  EXPECT_GT(img.at(50, 50), img.at(50 + 6, 50));
  EXPECT_GT(img.at(50 + 6, 50), img.at(50 + 9, 50));
  EXPECT_GE(img.at(50 + 9, 50), int(0.15 * 255));
  // Background stays black.
  EXPECT_EQ(img.at(2, 2), 0);
  EXPECT_EQ(img.at(97, 97), 0);
}

TEST(Renderer, DepthTestKeepsTheNearerSurfaceWhateverTheOrder) {
  Renderer r(OrbitFrame{}, SquareOptions(2));
  TriangleMesh near = Rectangle(-0.1f, -0.1f, 0.1f, 0.1f, 0.2f);
  // The far square is tilted in shading only: 60 deg -> shade 0.15 + 0.85 / 2.
  TriangleMesh far = Rectangle(-0.3f, -0.3f, 0.3f, 0.3f, -0.2f,
                               Eigen::Vector3f(0, std::sin(1.0471976f), std::cos(1.0471976f)));
  GrayImage a = r.Render(near, {0, 0}, &far);
  GrayImage b = r.Render(far, {0, 0}, &near);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.at(50, 50), 255);
  // Outside the near square: the far one, lit from the eye (known answer at
  // the pixel centre; the 2 x 2 samples differ from it by under a gray level).
  const Eigen::Vector3f eye(0, 0, 1), ray(0.5f / 50, 9.5f / 50, -1);
  const Eigen::Vector3f hit = eye + ray * (1.2f / 1.f);
  const float cosine = far.normals.col(0).dot((eye - hit).normalized());
  EXPECT_NEAR(a.at(50, 40), 255 * (0.15 + 0.85 * cosine), 1.5);
}

TEST(Renderer, BackFacesCulledOrLitFromBothSides) {
  TriangleMesh back = Rectangle(-0.2f, -0.2f, 0.2f, 0.2f, 0);
  back.triangles.row(1).swap(back.triangles.row(2));  // now faces away
  back.normals *= -1;
  RenderOptions o = SquareOptions(2);
  EXPECT_EQ(CountNonZero(Renderer(OrbitFrame{}, o).Render(back, {0, 0})), 0);
  o.cull_backfaces = false;
  GrayImage two_sided = Renderer(OrbitFrame{}, o).Render(back, {0, 0});
  EXPECT_EQ(CountNonZero(two_sided), 400);
  EXPECT_EQ(two_sided.at(50, 50), 255);  // |n.l|: the inner side is lit too
}

TEST(Renderer, BehindTheCameraIsNotDrawn) {
  Renderer r(OrbitFrame{}, SquareOptions(1));
  EXPECT_EQ(CountNonZero(r.Render(Rectangle(-0.2f, -0.2f, 0.2f, 0.2f, 1.5f), {0, 0})), 0);
}

TEST(Renderer, AnySizeAndConcurrentCallsAgree) {
  RenderOptions o = SquareOptions(3);
  o.width = 37;
  o.height = 51;
  Renderer r(OrbitFrame{}, o);
  TriangleMesh sphere = Sphere(Eigen::Vector3f(0.05f, 0, 0), 0.25f, 24, 48);
  GrayImage ref = r.Render(sphere, {20, 10});
  EXPECT_EQ(ref.width, 37);
  EXPECT_EQ(ref.height, 51);
  EXPECT_GT(CountNonZero(ref), 100);
  std::vector<GrayImage> out(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      // Interleave sizes so per-thread scratch is resized between calls.
      for (int k = 0; k < 20; ++k) out[i] = r.Render(sphere, {20, 10});
    });
  for (auto& t : threads) t.join();
  for (const GrayImage& img : out) EXPECT_EQ(img.pixels, ref.pixels);
}

TEST(RenderOptions, InvalidOptionsAreErrors) {
  auto invalid = [](auto change) {
    RenderOptions o;
    change(o);
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(Renderer(OrbitFrame{}, o), Error);
  };
  EXPECT_TRUE(RenderOptions{}.IsValid(nullptr));
  invalid([](RenderOptions& o) { o.width = 0; });
  invalid([](RenderOptions& o) { o.height = 4097; });
  invalid([](RenderOptions& o) { o.supersample = 0; });
  invalid([](RenderOptions& o) { o.supersample = 9; });
  invalid([](RenderOptions& o) { o.fov_deg = 0; });
  invalid([](RenderOptions& o) { o.fov_deg = 180; });
  invalid([](RenderOptions& o) { o.fov_deg = NAN; });
  invalid([](RenderOptions& o) { o.distance_m = 0; });
  invalid([](RenderOptions& o) { o.ambient = 1.5; });
  std::string why;
  RenderOptions o;
  o.supersample = 12;
  o.IsValid(&why);
  EXPECT_NE(why.find("supersample 12"), std::string::npos) << why;
}

TEST(Renderer, BadViewOrMeshIsAnError) {
  Renderer r(OrbitFrame{}, SquareOptions(1));
  TriangleMesh sq = Rectangle(-0.2f, -0.2f, 0.2f, 0.2f, 0);
  EXPECT_THROW(r.Render(sq, {0, 90}), Error);
  EXPECT_THROW(r.Render(sq, {NAN, 0}), Error);
  TriangleMesh bad = sq;
  bad.triangles(2, 1) = 4;
  EXPECT_THROW(r.Render(bad, {0, 0}), Error);
  EXPECT_THROW(r.Render(sq, {0, 0}, &bad), Error);
  bad = sq;
  bad.normals.resize(3, 3);
  EXPECT_THROW(r.Render(bad, {0, 0}), Error);
}

}  // namespace
}  // namespace grasptune
