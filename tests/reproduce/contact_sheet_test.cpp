#include "reproduce/contact_sheet.h"

#include <gtest/gtest.h>

#include <set>

#include "reproduce/bitmap_font.h"
#include "util/error.h"

namespace grasptune {
namespace {

TEST(BitmapFont, EveryGlyphIsDistinctAndInked) {
  const std::string chars = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ-:./=+_%?";
  std::set<uint64_t> seen;  // the 7 rows packed into one number
  for (char c : chars) {
    ASSERT_TRUE(HasGlyph(c)) << c;
    const uint8_t* rows = GlyphRows(c);
    uint64_t bits = 0;
    int ink = 0;
    for (int i = 0; i < kGlyphHeight; ++i) {
      const uint8_t r = rows[i];
      bits = bits << 8 | r;
      EXPECT_LT(r, 1 << kGlyphWidth) << "glyph '" << c << "' is wider than 5 columns";
      ink += __builtin_popcount(r);
    }
    EXPECT_GT(ink, 0) << c;
    EXPECT_TRUE(seen.insert(bits).second) << "glyph '" << c << "' duplicates another";
  }
  EXPECT_TRUE(HasGlyph('a'));  // lower case maps to upper case
  EXPECT_FALSE(HasGlyph('#'));
  EXPECT_EQ(GlyphRows('#'), GlyphRows('?'));
}

TEST(BitmapFont, DrawsWhereAskedAndClips) {
  RgbImage im(40, 20);
  DrawText(im, 2, 3, "1", {255, 0, 0}, 2);
  // '1' has its top row at column 2 only (0x04): a 2x2 block at (2 + 4, 3).
  EXPECT_EQ(im.at(6, 3)[0], 255);
  EXPECT_EQ(im.at(7, 4)[0], 255);
  EXPECT_EQ(im.at(6, 3)[1], 0);
  EXPECT_EQ(im.at(2, 3)[0], 0);
  EXPECT_EQ(TextWidth("AB", 1), 11);
  EXPECT_EQ(TextWidth("AB", 2), 22);
  EXPECT_EQ(TextWidth("", 3), 0);
  DrawText(im, 35, 15, "WWWW", {255, 255, 255}, 3);  // clipped, no crash
  DrawText(im, -50, -50, "W", {255, 255, 255}, 1);
}

TEST(ContactSheet, EvenlySpaced) {
  EXPECT_EQ(EvenlySpaced(60, 5), (std::vector<int>{0, 15, 30, 44, 59}));
  EXPECT_EQ(EvenlySpaced(3, 5), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(EvenlySpaced(7, 1), (std::vector<int>{0}));
  EXPECT_TRUE(EvenlySpaced(0, 3).empty());
}

// 2 classes x 4 actions x 3 views x 10 frames of 4x6 images whose pixels
// encode (class, action, view, frame), so the test can see which frame landed where.
Dataset Coded() {
  Dataset d;
  d.width = 4;
  d.height = 6;
  d.class_names = {"PG", "WH"};
  for (const auto& n : AngleNames()) d.joint_names.emplace_back(n);
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < 4; ++a)
      for (int v = 0; v < 3; ++v)
        for (int f = 0; f < 10; ++f) {
          const uint8_t code = uint8_t(c * 120 + a * 30 + v * 10 + f);
          d.images.insert(d.images.end(), 24, code);
          d.joints.insert(d.joints.end(), kNumAngles, 0.f);
          d.grasp_class.push_back(c);
          d.action.push_back(a);
          d.frame.push_back(f);
          d.view_azimuth_deg.push_back(-40.f + 40.f * v);
          d.view_elevation_deg.push_back(0);
        }
  return d;
}

TEST(ContactSheet, PlacesTheSampledFrames) {
  ContactSheetOptions o;
  o.actions = 2;
  o.frames = 3;
  o.views = 2;
  o.scale = 2;
  ContactSheetSummary s;
  RgbImage sheet = MakeContactSheet(Coded(), o, &s);
  auto px = [&](int x, int y) { return sheet.at(x, y); };
  EXPECT_EQ(s.rows, 4);
  EXPECT_EQ(s.view_groups, 2);
  EXPECT_EQ(s.columns, 3);
  EXPECT_EQ(s.cells_filled, 4 * 2 * 3);
  // Every expected code appears as an 8x12 gray block (scale 2), exactly once.
  std::multiset<int> found;
  for (int y = 0; y + 11 < sheet.height; ++y)
    for (int x = 0; x + 7 < sheet.width; ++x) {
      const uint8_t* p = px(x, y);
      const uint8_t* q = px(x + 7, y + 11);
      if (p[0] != p[1] || p[1] != p[2] || q[0] != p[0] || q[1] != p[0]) continue;
      bool block = true;
      for (int yy = y; yy < y + 12 && block; ++yy)
        for (int xx = x; xx < x + 8 && block; ++xx) {
          const uint8_t* r = px(xx, yy);
          block = r[0] == p[0] && r[1] == p[0] && r[2] == p[0];
        }
      const bool left_edge = x == 0 || px(x - 1, y)[0] != p[0];
      const bool top_edge = y == 0 || px(x, y - 1)[0] != p[0];
      if (block && left_edge && top_edge) found.insert(p[0]);
    }
  // Actions 0 and 3, views -40 and 40 (indices 0 and 2), frames 0, 5 and 9.
  for (int c = 0; c < 2; ++c)
    for (int a : {0, 3})
      for (int v : {0, 2})
        for (int f : EvenlySpaced(10, 3)) {
          const int code = c * 120 + a * 30 + v * 10 + f;
          EXPECT_EQ(found.count(code), 1u) << "class " << c << " action " << a << " view " << v
                                           << " frame " << f;
        }
}

TEST(ContactSheet, BadOptionsAndEmptyData) {
  ContactSheetOptions o;
  o.frames = 0;
  EXPECT_THROW(MakeContactSheet(Coded(), o), Error);
  Dataset empty;
  empty.width = empty.height = 1;
  EXPECT_THROW(MakeContactSheet(empty, ContactSheetOptions{}), Error);
}

}  // namespace
}  // namespace grasptune
