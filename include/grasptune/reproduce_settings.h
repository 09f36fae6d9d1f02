#pragma once
// The options of `grasptune reproduce`: the one declaration behind the C++
// API's Reproduce, Python's grasptune.reproduce and the command line (each
// maps its own spelling onto these fields). Standard library types only.
#include <cstdint>
#include <string>
#include <vector>

namespace grasptune::api {

struct ReproduceSettings {
  std::string out = "out";      // the results
  std::string cache = "cache";  // data sets and finished runs
  std::string hand;             // glTF hand mesh; empty: the default mesh
  std::vector<std::string> datasets;  // named data sets; empty: every one
  std::vector<std::string> methods;   // empty: every method
  // Presets of action-tuned: "best", "paper", "no-<departure>",
  // "paper+<departure>", or "ablation" (best, paper and every no-<departure>).
  std::vector<std::string> presets{"best", "paper"};
  std::vector<std::string> experiments;  // empty: every experiment the data set's views allow
  std::vector<double> views;             // data set azimuths instead of the preset's
  int split_train = 5, split_validation = 5, split_test = 10;  // actions per class
  std::uint64_t seed = 1;                // of the data, the splits and the training
  int repeats = 5;                       // independent action splits per experiment
  int actions = 0, frames = 0;           // > 0: per class and per action instead of the preset's
  int components = 0;                    // features D; 0: each preset's (best 50, paper 30)
  std::string features = "pca";          // a registered feature extractor
  std::string grasp_table;               // a JSON grasp table whose classes replace or add to the built-in ones
  std::string scatter = "synergy";       // posture scatter of the repeats: synergy or independent
  int threads = 0;                       // 0: every core; the results do not depend on it
  bool quick = false;                    // one grid point per network, short training: a smoke test
  bool fresh = false;                    // recompute every run even where the cache holds it
  bool robust = true;                    // ROBUST: perturbed test frames on repeat 0 (DA-TEST, DV-TEST-1 of paper)
};

}  // namespace grasptune::api
