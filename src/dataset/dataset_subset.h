#pragma once
// A data set's frames of some grasp classes, viewpoints and actions: the
// frames keep their order and labels (class indices still index the whole
// class_names), and the objects of the actions kept stay with them.
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace grasptune {

// Which frames to keep; an empty list keeps every value of its label.
struct DatasetSelection {
  std::vector<std::string> classes;  // class names
  std::vector<double> views;         // view azimuths, degrees
  std::vector<int> actions;          // action indices (within their class)
};

// Throws Error naming `source` for a class, view or action the data set does
// not hold, and when the selection keeps no frame.
Dataset SelectDataset(const Dataset& data, const DatasetSelection& selection, const std::string& source);

}  // namespace grasptune
