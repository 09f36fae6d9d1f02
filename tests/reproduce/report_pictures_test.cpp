#include "reproduce/report_pictures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "util/error.h"

namespace grasptune {
namespace {

bool Is(const uint8_t* p, uint8_t r, uint8_t g, uint8_t b) { return p[0] == r && p[1] == g && p[2] == b; }

// Pixels of one colour in column x.
int ColumnCount(RgbImage& im, int x, uint8_t r, uint8_t g, uint8_t b) {
  int n = 0;
  for (int y = 0; y < im.height; ++y) n += Is(im.at(x, y), r, g, b);
  return n;
}

// The columns holding a colour, left to right, as runs [first, last].
std::vector<std::pair<int, int>> ColourRuns(RgbImage& im, uint8_t r, uint8_t g, uint8_t b, int min_height) {
  std::vector<std::pair<int, int>> runs;
  for (int x = 0; x < im.width; ++x) {
    if (ColumnCount(im, x, r, g, b) < min_height) continue;
    if (!runs.empty() && runs.back().second == x - 1)
      runs.back().second = x;
    else
      runs.push_back({x, x});
  }
  return runs;
}

// The first series is drawn in (0, 114, 178), the second in (230, 159, 0).
TEST(GroupedBarChart, BarHeightsFollowTheValuesAndGapsAreLeft) {
  ChartSeries a{"ours", {0.2, 0.4, 0.1}, {0.0, 0.05, std::nullopt}};
  ChartSeries b{"paper", {0.4, std::nullopt, NAN}, {}};
  RgbImage im = GroupedBarChart("RMS", {"-20", "0", "20"}, {a, b});
  ASSERT_GT(im.width, 0);
  // Series a: three bars (its legend swatch is 8 px high: ignored with a
  // minimum of 10 px), heights in the ratio of the values.
  const auto runs_a = ColourRuns(im, 0, 114, 178, 10);
  ASSERT_EQ(runs_a.size(), 3u);
  const int h0 = ColumnCount(im, runs_a[0].first, 0, 114, 178);
  const int h1 = ColumnCount(im, runs_a[1].first, 0, 114, 178);
  const int h2 = ColumnCount(im, runs_a[2].first, 0, 114, 178);
  // The axis reaches the largest mean + sd (0.45); 170 px of plot.
  EXPECT_NEAR(h1, std::lround(0.4 / 0.45 * 170), 1);
  EXPECT_NEAR(double(h0) / h1, 0.5, 0.02);
  EXPECT_NEAR(double(h2) / h1, 0.25, 0.02);
  // Series b: one bar only (missing and NaN values leave gaps), as tall as
  // a's second one.
  const auto runs_b = ColourRuns(im, 230, 159, 0, 10);
  ASSERT_EQ(runs_b.size(), 1u);
  EXPECT_NEAR(ColumnCount(im, runs_b[0].first, 230, 159, 0), h1, 1);
  EXPECT_GT(runs_b[0].first, runs_a[0].second);  // beside a's first bar
  EXPECT_LT(runs_b[0].first, runs_a[1].first);
  // The whisker of a's second bar (sd 0.05): ink in its centre column from
  // mean - sd to mean + sd, nothing just above.
  const int x1 = runs_a[1].first, cx = (runs_a[1].first + runs_a[1].second) / 2;
  int base = 0;
  for (int y = 0; y < im.height; ++y)
    if (Is(im.at(x1, y), 0, 114, 178)) base = y + 1;
  const int hi = int(std::lround(0.45 / 0.45 * 170)), lo = int(std::lround(0.35 / 0.45 * 170));
  for (int y = base - hi; y <= base - lo; ++y) EXPECT_TRUE(Is(im.at(cx, y), 20, 20, 20)) << "row " << y;
  EXPECT_FALSE(Is(im.at(cx, base - hi - 1), 20, 20, 20));
  // a's first bar has sd 0: no whisker, the bar's colour up to its top.
  const int c0 = (runs_a[0].first + runs_a[0].second) / 2;
  EXPECT_EQ(ColumnCount(im, c0, 0, 114, 178), h0);
}

TEST(GroupedBarChart, BadShapesAreErrors) {
  EXPECT_THROW(GroupedBarChart("t", {}, {ChartSeries{"a", {}, {}}}), Error);
  EXPECT_THROW(GroupedBarChart("t", {"x"}, {}), Error);
  EXPECT_THROW(GroupedBarChart("t", {"x", "y"}, {ChartSeries{"a", {1.0}, {}}}), Error);
  EXPECT_THROW(GroupedBarChart("t", {"x"}, {ChartSeries{"a", {1.0}, {0.1, 0.2}}}), Error);
  // All values missing: an empty plot, no error.
  RgbImage im = GroupedBarChart("t", {"x"}, {ChartSeries{"a", {std::nullopt}, {}}});
  EXPECT_GT(im.width, 0);
}

}  // namespace
}  // namespace grasptune
