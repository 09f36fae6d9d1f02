#pragma once
// The options of a training run, as `grasptune train` takes them: the one
// declaration behind the C++ API's Train, Python's grasptune.train and the
// command line (each maps its own spelling onto these fields). Standard
// library types only.
#include <cstdint>
#include <string>
#include <vector>

namespace grasptune::api {

struct TrainSettings {
  std::vector<std::string> classes{"PG", "WH"};
  std::vector<double> views{0};
  double elevation = 0;
  int split_train = 5, split_validation = 5, split_test = 10;  // actions per class
  std::uint64_t seed = 1;
  int components = 0;  // features D; 0: the preset's (best 50, paper 30)
  std::string features = "pca";
  std::string preset = "best";  // "best", "paper", "paper-strict", "no-<departure>" or "paper+<departure>"
  bool quick = false;  // one grid point per network
  int threads = 0;
  // Overrides of the preset; empty or negative: the preset's.
  std::vector<int> mdn_hidden, mdn_kernels, mlp_hidden;  // the grids
  std::string mdn_optimizer;                             // scg, rprop, adam
  std::string mdn_select;                                // estimate, likelihood
  std::string mdn_skip;                                  // shared, module, none
  int mdn_iterations = -1, mlp_iterations = -1;          // > 0: iteration caps
  int mdn_patience = -1, mlp_patience = -1;              // >= 0: early-stopping patience (0: off)
};

}  // namespace grasptune::api
