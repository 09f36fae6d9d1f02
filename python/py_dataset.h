#pragma once
#include <string>

#include "dataset/dataset.h"

namespace grasptune::python {

// A data set and where it came from (a file, or "<generated>"): the source is
// what a model trained on it records, as the command line records the path.
struct PyDataset {
  Dataset data;
  std::string source;
};

}  // namespace grasptune::python
