#include "reproduce/report_pictures.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reproduce/bitmap_font.h"
#include "util/error.h"

namespace grasptune {
namespace {

// A value for an axis label: 2 significant digits below 10.
std::string AxisLabel(double v) { return v >= 10 ? fmt::format("{:.0f}", v) : fmt::format("{:.2g}", v); }

bool Finite(const std::optional<double>& v) { return v && std::isfinite(*v); }

// Series s's sd at group g: 0 where it has none, or none that is finite and
// positive.
double SdAt(const ChartSeries& s, size_t g) {
  return !s.sd.empty() && Finite(s.sd[g]) ? std::max(*s.sd[g], 0.0) : 0.0;
}

}  // namespace

RgbImage GroupedBarChart(const std::string& title, const std::vector<std::string>& groups,
                         const std::vector<ChartSeries>& series) {
  if (groups.empty() || series.empty()) Fail("bar chart '{}': no groups or no series", title);
  for (const auto& s : series)
    if (s.mean.size() != groups.size() || (!s.sd.empty() && s.sd.size() != groups.size()))
      Fail("bar chart '{}': series '{}' has {} values for {} groups", title, s.name, s.mean.size(), groups.size());
  // Colour-blind-safe hues (Okabe and Ito), then grey.
  static const Rgb kColours[] = {{0, 114, 178}, {230, 159, 0}, {0, 158, 115}, {204, 121, 167},
                                 {86, 180, 233}, {213, 94, 0},  {240, 228, 66}, {120, 120, 120}};
  constexpr int kColourCount = int(sizeof kColours / sizeof kColours[0]);
  const Rgb ink{20, 20, 20}, grid{215, 215, 215};
  const int bars = int(series.size()), groups_n = int(groups.size()), gap = 10;
  const int left = 34, top_margin = 30, plot = 170, bottom = 20;
  // A legend entry: swatch, gap, name, gap.
  auto legend_entry = [](const ChartSeries& s) { return 14 + TextWidth(s.name) + 10; };
  int legend_w = 0;
  for (const auto& s : series) legend_w += legend_entry(s);
  // Bars 7 px wide at least, wider (up to 16) where the title or legend
  // leave room: the groups span the chart.
  const int min_width = std::max(legend_w + 16, TextWidth(title, 2) + 16);
  const int bar = std::clamp((min_width - left - gap - 4) / groups_n - gap, 7 * bars, 16 * bars) / bars;
  const int group_w = bars * bar + gap;
  const int width = std::max(left + groups_n * group_w + gap + 4, min_width);
  RgbImage img(width, top_margin + plot + bottom + 14, 255);

  double top = 0;
  for (const auto& s : series)
    for (size_t g = 0; g < groups.size(); ++g)
      if (Finite(s.mean[g])) top = std::max(top, *s.mean[g] + SdAt(s, g));
  if (!(top > 0) || !std::isfinite(top)) top = 1;

  DrawText(img, 8, 6, title, ink, 2);
  const int base = top_margin + plot;
  for (int k = 0; k <= 4; ++k) {
    const int y = base - k * plot / 4;
    FillRect(img, left, y, img.width - 4 - left, 1, grid);
    DrawText(img, 2, y - 3, AxisLabel(top * k / 4), ink);
  }
  auto height = [&](double v) { return int(std::lround(std::clamp(v, 0.0, top) / top * plot)); };
  for (size_t g = 0; g < groups.size(); ++g) {
    const int x0 = left + gap + int(g) * group_w;
    for (int b = 0; b < bars; ++b) {
      const ChartSeries& s = series[b];
      if (!Finite(s.mean[g])) continue;
      const Rgb c = kColours[b % kColourCount];
      const int bx = x0 + b * bar, h = height(*s.mean[g]);
      FillRect(img, bx, base - h, bar - 1, h, c);
      if (const double sd = SdAt(s, g); sd > 0) {
        const int lo = height(*s.mean[g] - sd), hi = height(*s.mean[g] + sd);
        const int cx = bx + (bar - 2) / 2;  // the bar's middle column (it is bar - 1 wide)
        FillRect(img, cx, base - hi, 1, hi - lo + 1, ink);
        FillRect(img, cx - 2, base - hi, 5, 1, ink);
        FillRect(img, cx - 2, base - lo, 5, 1, ink);
      }
    }
    DrawText(img, x0 + (bars * bar - TextWidth(groups[g])) / 2, base + 5, groups[g], ink);
  }
  FillRect(img, left, base, img.width - 4 - left, 1, ink);
  // Legend under the axis labels.
  int lx = 8;
  const int ly = base + bottom;
  for (int b = 0; b < bars; ++b) {
    FillRect(img, lx, ly, 8, 8, kColours[b % kColourCount]);
    DrawText(img, lx + 12, ly + 1, series[b].name, ink);
    lx += legend_entry(series[b]);
  }
  return img;
}

RgbImage PoseSheet(const HandModel& hand, const RenderOptions& render, const std::vector<SheetCell>& cells,
                   int columns) {
  const Renderer renderer(hand, render);
  const int w = render.width, h = render.height, pad = 6, caption = 12;
  const int cell_w = 2 * w + 3 * pad, cell_h = h + caption + 2 * pad;
  columns = std::max(1, std::min<int>(columns, int(cells.size())));
  const int rows = (int(cells.size()) + columns - 1) / columns;
  RgbImage sheet(columns * cell_w, std::max(1, rows) * cell_h, 40);
  for (size_t i = 0; i < cells.size(); ++i) {
    const int x0 = int(i % columns) * cell_w, y0 = int(i / columns) * cell_h;
    const SheetCell& c = cells[i];
    sheet.Paste(c.input, x0 + pad, y0 + pad);
    GrayImage est = renderer.Render(hand.Pose(c.estimate), c.view);
    sheet.Paste(est, x0 + 2 * pad + w, y0 + pad);
    DrawText(sheet, x0 + pad, y0 + pad + h + 3, c.caption, Rgb{255, 255, 255});
  }
  return sheet;
}

}  // namespace grasptune
