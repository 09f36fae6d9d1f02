#include "util/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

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
