#pragma once
// A contact sheet of sample frames from a data set: one row per (class,
// action), one column group per viewpoint, frames of the action left to right
// within a group; labelled, with grid lines.
#include "dataset/dataset.h"
#include "util/image.h"

namespace grasptune {

struct ContactSheetOptions {
  int actions = 3;  // per class, evenly spaced over the class's actions
  int frames = 5;   // per action, evenly spaced from the first to the last frame
  int views = 5;    // evenly spaced over the data set's viewpoints; 0: all
  int scale = 1;    // integer magnification of each frame
  bool IsValid(std::string* error) const;
};

struct ContactSheetSummary {
  int rows = 0, view_groups = 0, columns = 0, cells_filled = 0;
};

RgbImage MakeContactSheet(const Dataset& data, const ContactSheetOptions& options,
                          ContactSheetSummary* summary = nullptr);

// `count` indices evenly spaced over [0, n), first and last included.
std::vector<int> EvenlySpaced(int n, int count);

}  // namespace grasptune
