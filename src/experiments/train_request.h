#pragma once
// The options of a training run as `grasptune train`, Python's
// grasptune.train and the C++ API's TrainSettings give them, mapped to a
// BankSpec in one place: a preset, then each override the caller set.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/bank_builder.h"

namespace grasptune {

struct TrainRequest {
  std::vector<std::string> classes{"PG", "WH"};
  std::vector<double> views{0};  // module azimuths, degrees
  double elevation = 0;
  SplitOptions split;
  uint64_t seed = 1;
  int components = 30;
  std::string features = "pca";
  std::string preset = "best";  // "best", "paper", "paper-strict", "no-<departure>" or "paper+<departure>"
  bool quick = false;           // one grid point per network (a smoke test)
  int threads = 0;
  // Overrides of the preset; empty or negative: the preset's.
  std::vector<int> mdn_hidden, mdn_kernels, mlp_hidden;  // the grids
  std::string mdn_optimizer;                             // scg, rprop, adam
  std::string mdn_select;                                // estimate, likelihood
  std::string mdn_skip;                                  // shared, module, none
  int mdn_iterations = -1, mlp_iterations = -1;          // > 0: iteration caps
  int mdn_patience = -1, mlp_patience = -1;              // >= 0: early-stopping patience (0: off)
};

// How a caller names its options in messages: "--mdn-select" on the command
// line, "mdn_select" in Python (the default).
using OptionNamer = std::function<std::string(std::string_view field)>;
std::string CommandLineOptionName(std::string_view field);

// The checked spec; throws Error naming the option at fault.
BankSpec ToBankSpec(const TrainRequest& request, const OptionNamer& name = nullptr);

}  // namespace grasptune
