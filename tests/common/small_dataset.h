#pragma once
// The small data set the generator, protocol and cache tests generate: the
// classes PG and WH (or those given), 24x33 images without supersampling,
// and the views, actions, frames and seed of the test. (Header only, for the
// test programs that link the data set stage.)
#include <cstdint>
#include <string>
#include <vector>

#include "dataset/generator.h"

namespace grasptune::test_support {

inline GenerateOptions SmallDatasetOptions(std::vector<double> views, int actions, int frames, uint64_t seed,
                                           std::vector<std::string> classes = {"PG", "WH"}) {
  GenerateOptions o;
  o.classes = std::move(classes);
  o.azimuths_deg = std::move(views);
  o.actions = actions;
  o.action.frames = frames;
  o.render.width = 24;
  o.render.height = 33;
  o.render.supersample = 1;
  o.seed = seed;
  return o;
}

}  // namespace grasptune::test_support
