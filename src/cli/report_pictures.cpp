#include "cli/report_pictures.h"

#include <algorithm>

#include "cli/bitmap_font.h"

namespace grasptune {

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
