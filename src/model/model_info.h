#pragma once
// What a model file records about its training (ModuleBank::info(), written
// by BuildBank), as typed fields: every caller reads the image size, the
// classes, the views and the split from here, never from the JSON with a
// default. A missing field or one of the wrong type is an Error naming the
// file and the field.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grasptune {

// The action split the model was trained on (ActionSplit's record).
struct ModelSplit {
  std::string sizes;  // "5/5/10": actions per class for training/validation/test
  uint64_t seed = 0;
  std::map<std::string, std::vector<int>> train, validation, test;  // class -> action indices
};

struct ModelInfo {
  int image_width = 0, image_height = 0;  // the frames it was trained on
  std::vector<std::string> classes;       // grasp classes of its modules, in training order
  std::vector<double> views;              // module azimuths (degrees), in training order
  double elevation = 0;                   // module elevation (degrees)
  int components = 0;                     // features D
  std::string features;                   // the feature extractor's name
  uint64_t seed = 0;                      // of the split, the features and every training job
  ModelSplit split;
  nlohmann::json train_options;  // BankTrainOptions::ToJson() of the run: an object
  nlohmann::json dataset;        // the data set it came from (source, seed, version, generator options): an object

  // Throws Error naming `source` and the field when one is missing or of
  // the wrong type; never a nlohmann exception.
  static ModelInfo FromJson(const nlohmann::json& j, const std::string& source);
};

}  // namespace grasptune
