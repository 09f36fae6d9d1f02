// Any PNG in (bit depths 1-16; gray, gray + alpha, RGB, RGBA, palette with
// transparency; interlaced) comes out as 8-bit gray by the documented rules,
// and FitImage fits any size into the model's keeping the aspect ratio.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <filesystem>
#include <random>

#include "util/error.h"
#include "util/image.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

struct PngSpec {
  int width = 0, height = 0, color = PNG_COLOR_TYPE_GRAY, depth = 8;
  bool interlaced = false;
  std::vector<png_color> palette;
  std::vector<png_byte> transparency;  // palette alpha
};

// Writes rows of raw samples (already packed for `depth`, big-endian for 16).
void WriteRawPng(const fs::path& path, const PngSpec& s, const std::vector<std::vector<uint8_t>>& rows) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    FAIL() << "libpng could not write the test image";
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(s.width), png_uint_32(s.height), s.depth, s.color,
               s.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!s.palette.empty()) png_set_PLTE(png, info, s.palette.data(), int(s.palette.size()));
  if (!s.transparency.empty()) png_set_tRNS(png, info, s.transparency.data(), int(s.transparency.size()), nullptr);
  png_write_info(png, info);
  std::vector<png_bytep> pointers;
  for (const auto& r : rows) pointers.push_back(const_cast<png_bytep>(r.data()));
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

PngSpec Spec(int width, int height, int color = PNG_COLOR_TYPE_GRAY, int depth = 8) {
  PngSpec s;
  s.width = width;
  s.height = height;
  s.color = color;
  s.depth = depth;
  return s;
}

fs::path Temp(const std::string& name) {
  return test_support::TestTempDir() / name;
}

// One row of 8-bit samples per pixel list.
GrayImage ReadBack(const std::string& name, const PngSpec& s, const std::vector<std::vector<uint8_t>>& rows) {
  const fs::path p = Temp(name);
  WriteRawPng(p, s, rows);
  GrayImage g = ReadPngGray(p);
  fs::remove(p);
  return g;
}

TEST(PngInput, EightBitGrayKeepsItsValues) {
  const GrayImage g = ReadBack("g8.png", Spec(3, 1), {{0, 77, 255}});
  ASSERT_EQ(g.width, 3);
  EXPECT_EQ(g.pixels, (std::vector<uint8_t>{0, 77, 255}));
}

TEST(PngInput, SixteenBitSamplesAreScaledWithRounding) {
  // v * 257 is the 16-bit form of the 8-bit v; 1000 is 3.89 in 8 bits.
  const GrayImage g = ReadBack("g16.png", Spec(4, 1, PNG_COLOR_TYPE_GRAY, 16),
                               {{0x00, 0x00, 0x4d, 0x4d, 0x03, 0xe8, 0xff, 0xff}});
  EXPECT_EQ(g.pixels, (std::vector<uint8_t>{0, 77, 4, 255}));
  const GrayImage rgb = ReadBack("rgb16.png", Spec(1, 1, PNG_COLOR_TYPE_RGB, 16), {{0x64, 0x64, 0x64, 0x64, 0x64, 0x64}});
  EXPECT_EQ(rgb.pixels, (std::vector<uint8_t>{100}));
}

TEST(PngInput, LowBitDepthGrayIsExpanded) {
  EXPECT_EQ(ReadBack("g1.png", Spec(8, 1, PNG_COLOR_TYPE_GRAY, 1), {{0b10100000}}).pixels,
            (std::vector<uint8_t>{255, 0, 255, 0, 0, 0, 0, 0}));
  EXPECT_EQ(ReadBack("g2.png", Spec(4, 1, PNG_COLOR_TYPE_GRAY, 2), {{0b00011011}}).pixels,
            (std::vector<uint8_t>{0, 85, 170, 255}));
  EXPECT_EQ(ReadBack("g4.png", Spec(2, 1, PNG_COLOR_TYPE_GRAY, 4), {{0x8f}}).pixels, (std::vector<uint8_t>{136, 255}));
}

TEST(PngInput, ColourBecomesIntegerLuma) {
  // (77 R + 150 G + 29 B + 128) / 256: red 77, green 149, blue 29, gray itself.
  const GrayImage g = ReadBack("rgb8.png", Spec(4, 1, PNG_COLOR_TYPE_RGB, 8),
                               {{255, 0, 0, 0, 255, 0, 0, 0, 255, 100, 100, 100}});
  EXPECT_EQ(g.pixels, (std::vector<uint8_t>{77, 149, 29, 100}));
}

TEST(PngInput, TransparencyIsCompositedOntoBlack) {
  EXPECT_EQ(ReadBack("rgba.png", Spec(3, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8),
                     {{200, 200, 200, 128, 200, 200, 200, 0, 90, 90, 90, 255}})
                .pixels,
            (std::vector<uint8_t>{100, 0, 90}));
  EXPECT_EQ(ReadBack("ga.png", Spec(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8), {{255, 51, 10, 255}}).pixels,
            (std::vector<uint8_t>{51, 10}));
  const GrayImage ga16 =
      ReadBack("ga16.png", Spec(1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16), {{0xff, 0xff, 0x80, 0x80}});
  EXPECT_EQ(ga16.pixels, (std::vector<uint8_t>{128}));
}

TEST(PngInput, PaletteWithTransparency) {
  PngSpec s = Spec(3, 1, PNG_COLOR_TYPE_PALETTE, 8);
  s.palette = {{0, 0, 0}, {255, 255, 255}, {10, 20, 30}};
  s.transparency = {255, 128};  // index 1 half transparent, index 2 opaque (no entry)
  EXPECT_EQ(ReadBack("pal8.png", s, {{2, 1, 0}}).pixels, (std::vector<uint8_t>{18, 128, 0}));
  PngSpec s4 = Spec(4, 1, PNG_COLOR_TYPE_PALETTE, 4);
  s4.palette = {{0, 0, 0}, {255, 255, 255}, {100, 100, 100}};
  EXPECT_EQ(ReadBack("pal4.png", s4, {{0x21, 0x02}}).pixels, (std::vector<uint8_t>{100, 255, 0, 100}));
}

TEST(PngInput, InterlacedEqualsProgressive) {
  std::mt19937 rng(3);
  std::vector<std::vector<uint8_t>> rows(13, std::vector<uint8_t>(11));
  for (auto& r : rows)
    for (auto& v : r) v = uint8_t(rng());
  PngSpec plain = Spec(11, 13);
  PngSpec adam7 = plain;
  adam7.interlaced = true;
  const GrayImage a = ReadBack("plain.png", plain, rows), b = ReadBack("adam7.png", adam7, rows);
  EXPECT_EQ(a.pixels, b.pixels);
  ASSERT_EQ(a.pixels.size(), 11u * 13);
  EXPECT_EQ(a.at(4, 7), rows[7][4]);
}

TEST(PngInput, HugeOrDamagedFilesAreClearErrors) {
  const fs::path wide = Temp("wide.png");
  WriteRawPng(wide, Spec(20000, 1), {std::vector<uint8_t>(20000, 7)});
  try {
    ReadPngGray(wide);
    FAIL() << "a 20000-pixel-wide PNG was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(wide.string()), std::string::npos) << e.what();
  }
  // Cut off in the middle of the image data.
  const fs::path cut = Temp("cut.png");
  WriteRawPng(cut, Spec(64, 64), std::vector<std::vector<uint8_t>>(64, std::vector<uint8_t>(64, 9)));
  fs::resize_file(cut, fs::file_size(cut) / 2);
  EXPECT_THROW(ReadPngGray(cut), Error);
  fs::remove(wide);
  fs::remove(cut);
}

GrayImage Uniform(int w, int h, uint8_t v) { return GrayImage(w, h, v); }

TEST(FitImage, TheModelSizeIsUnchanged) {
  GrayImage g(5, 4);
  for (size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = uint8_t(i * 13);
  EXPECT_EQ(FitImage(g, 5, 4).pixels, g.pixels);
}

TEST(FitImage, HalvingAveragesEachTwoByTwoBlock) {
  GrayImage g(8, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) g.at(x, y) = uint8_t(10 * (x / 2) + 40 * (y / 2) + (x % 2) * 2);  // block mean +1
  const GrayImage f = FitImage(g, 4, 3);
  ASSERT_EQ(f.width, 4);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(f.at(x, y), 10 * x + 40 * y + 1) << x << "," << y;
}

TEST(FitImage, DoublingRepeatsEachPixel) {
  GrayImage g(2, 2);
  g.pixels = {10, 20, 30, 40};
  const GrayImage f = FitImage(g, 4, 4);
  EXPECT_EQ(f.pixels, (std::vector<uint8_t>{10, 10, 20, 20, 10, 10, 20, 20, 30, 30, 40, 40, 30, 30, 40, 40}));
}

TEST(FitImage, KeepsTheAspectRatioAndPadsWithBackground) {
  // A square into a tall model: 4x4 content centred in 4x8, rows 0-1 and 6-7 background.
  const GrayImage f = FitImage(Uniform(10, 10, 200), 4, 8, 3);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(f.at(x, y), (y >= 2 && y < 6) ? 200 : 3) << x << "," << y;
  // A wide image into the same model: full width, centred rows.
  const GrayImage w = FitImage(Uniform(40, 10, 90), 4, 8);
  for (int y = 0; y < 8; ++y) EXPECT_EQ(w.at(0, y), y == 3 ? 90 : 0) << y;  // 4x1 content at row (8 - 1) / 2
}

TEST(FitImage, AnyFactorKeepsTheMeanBrightness) {
  std::mt19937 rng(7);
  GrayImage g(301, 177);
  double sum = 0;
  for (auto& v : g.pixels) sum += (v = uint8_t(rng() % 256));
  const GrayImage f = FitImage(g, 98, 135);  // s = 98 / 301: 98 x 58 content
  double fsum = 0;
  int n = 0;
  for (int y = 0; y < 135; ++y)
    for (int x = 0; x < 98; ++x)
      if (y >= 38 && y < 38 + 58) fsum += f.at(x, y), ++n;
  EXPECT_EQ(n, 98 * 58);
  EXPECT_NEAR(fsum / n, sum / double(g.pixels.size()), 0.6);
  EXPECT_THROW(FitImage(GrayImage(), 4, 4), Error);
  EXPECT_THROW(FitImage(g, 0, 4), Error);
}

}  // namespace
}  // namespace grasptune
