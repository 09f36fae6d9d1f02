#pragma once
// Pictures for reports: bar charts (ours beside the paper's, by viewpoint) and
// sheets of input image | rendering of the estimated pose | E_NORM, like the
// paper's Table 4. Drawn with the built-in bitmap font (cli/bitmap_font.h).
#include <optional>
#include <string>
#include <vector>

#include "hand/angles.h"
#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/image.h"

namespace grasptune {

struct BarGroup {
  std::string label;               // "-20", "PG 0", ...
  std::optional<double> ours, paper;  // missing bars are left out
};

// Two bars per group (ours dark blue, paper orange), a y axis from 0 to the
// largest value, the value printed above each bar.
RgbImage BarChart(const std::string& title, const std::vector<BarGroup>& groups);

struct SheetCell {
  GrayImage input;
  JointAngles estimate;
  View view;           // view to render the estimate from
  std::string caption;  // e.g. "PG 20 E 12.3"
};

// One row per cell: input, rendering of the estimated pose, caption below.
// `columns` cells per row of the sheet.
RgbImage PoseSheet(const HandModel& hand, const RenderOptions& render, const std::vector<SheetCell>& cells,
                   int columns);

}  // namespace grasptune
