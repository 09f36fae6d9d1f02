#include "util/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

TEST(GrayLevel, EqualsLroundClamped) {
  // The inline rounding is clamp(std::lround(v), 0, 255) for doubles and
  // floats: halves away from zero, the neighbours of every half, out of range.
  auto reference = [](double v) { return uint8_t(std::clamp(std::lround(v), 0L, 255L)); };
  std::vector<double> values{-1e300, -256, -1, -0.5, -0.49999999999999994, -0.0, 0.0, 1e-300, 255.49999999999997,
                             255.5, 256, 1e9, 1e18, std::nan("")};
  for (int i = -2; i <= 512; ++i) {
    const double half = i * 0.5;
    values.push_back(half);
    values.push_back(std::nextafter(half, -1e9));
    values.push_back(std::nextafter(half, 1e9));
    values.push_back(double(std::nextafter(float(half), -1e9f)));
    values.push_back(double(std::nextafter(float(half), 1e9f)));
    values.push_back(half + 0.123456789);
  }
  for (double v : values) {
    EXPECT_EQ(GrayLevel(v), reference(v)) << v;
    const float f = float(v);
    if (std::isnan(f) || std::abs(f) < 2e9f) {  // the float form holds below 2^31
      EXPECT_EQ(GrayLevel(f), uint8_t(std::clamp(int(std::lround(f)), 0, 255))) << f;
    }
  }
}

TEST(Png, GrayRoundTrip) {
  GrayImage img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) img.at(x, y) = static_cast<uint8_t>(x * 30 + y);
  fs::path p = test_support::TestTempDir() / "roundtrip.png";
  WritePng(p, img);
  GrayImage back = ReadPngGray(p);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, img.pixels);
  fs::remove(p);
}

TEST(Png, BadInputIsAClearError) {
  fs::path p = test_support::TestTempDir() / "not_a_png.png";
  { std::ofstream(p) << "not a png"; }
  EXPECT_THROW(ReadPngGray(p), Error);
  EXPECT_THROW(ReadPngGray("/nonexistent/x.png"), Error);
  GrayImage img(3, 3);
  EXPECT_THROW(WritePng("/nonexistent-dir/x.png", img), Error);
  fs::remove(p);
}

TEST(Png, FailedWriteLeavesNoFile) {
  fs::path p = test_support::TestTempDir() / "empty.png";
  fs::remove(p);
  EXPECT_THROW(WritePng(p, GrayImage()), Error);
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace grasptune
