#pragma once
// Pictures for reports: a bar chart of a metric per test set, methods side by
// side with their spread over repeats, and sheets of input image | rendering
// of the estimated pose | E_NORM, like the paper's Table 4. Text in the
// built-in bitmap font (cli/bitmap_font.h).
#include <optional>
#include <string>
#include <vector>

#include "pose/angles.h"
#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/image.h"

namespace grasptune {

// One method's bars: a value (and its sd, drawn as a whisker) per group;
// missing or non-finite values leave a gap.
struct ChartSeries {
  std::string name;
  std::vector<std::optional<double>> mean, sd;
};

// Bars per group (groups[g] labels the g-th value of every series), one
// colour per series in order, a legend, a y axis from 0 to the largest
// mean + sd. Throws Error when a series has another number of values than
// there are groups, or there are no groups or series.
RgbImage GroupedBarChart(const std::string& title, const std::vector<std::string>& groups,
                         const std::vector<ChartSeries>& series);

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
