#include "cli/report_pictures.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cli/bitmap_font.h"

namespace grasptune {
namespace {

std::string Short(double v) { return v >= 10 ? fmt::format("{:.0f}", v) : fmt::format("{:.2g}", v); }

}  // namespace

RgbImage BarChart(const std::string& title, const std::vector<BarGroup>& groups) {
  constexpr int kBar = 14, kGap = 12, kLeft = 40, kTop = 34, kPlot = 160, kBottom = 40;
  const Rgb ours{40, 80, 170}, paper{235, 140, 30}, ink{20, 20, 20}, grid{210, 210, 210};
  const int width = std::max(kLeft + int(groups.size()) * (2 * kBar + kGap) + kGap, TextWidth(title, 2) + 20);
  RgbImage img(std::max(width, 260), kTop + kPlot + kBottom, 255);
  double top = 0;
  for (const auto& g : groups) top = std::max({top, g.ours.value_or(0), g.paper.value_or(0)});
  if (!(top > 0) || !std::isfinite(top)) top = 1;
  DrawText(img, 8, 6, title, ink, 2);
  // Legend.
  FillRect(img, img.width - 110, 8, 8, 8, ours);
  DrawText(img, img.width - 98, 9, "OURS", ink);
  FillRect(img, img.width - 60, 8, 8, 8, paper);
  DrawText(img, img.width - 48, 9, "PAPER", ink);
  const int base = kTop + kPlot;
  for (int k = 0; k <= 4; ++k) {
    const int y = base - k * kPlot / 4;
    FillRect(img, kLeft, y, img.width - 4 - kLeft, 1, grid);
    DrawText(img, 2, y - 3, Short(top * k / 4), ink);
  }
  int x = kLeft + kGap;
  for (const auto& g : groups) {
    auto bar = [&](const std::optional<double>& v, int bx, Rgb c) {
      if (!v || !std::isfinite(*v)) return;
      const int h = int(std::lround(std::min(*v, top) / top * kPlot));
      FillRect(img, bx, base - h, kBar, h, c);
      DrawText(img, bx, base - h - 9, Short(*v), ink);
    };
    bar(g.ours, x, ours);
    bar(g.paper, x + kBar, paper);
    DrawText(img, x + kBar - TextWidth(g.label) / 2, base + 6, g.label, ink);
    x += 2 * kBar + kGap;
  }
  FillRect(img, kLeft, base, img.width - 4 - kLeft, 1, ink);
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
