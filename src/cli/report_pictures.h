#pragma once
// Pictures for reports: sheets of input image | rendering of the estimated
// pose | E_NORM, like the paper's Table 4, captions in the built-in bitmap
// font (cli/bitmap_font.h).
#include <string>
#include <vector>

#include "hand/angles.h"
#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/image.h"

namespace grasptune {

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
