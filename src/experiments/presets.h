#pragma once
// Named configurations of the action-tuned bank's training:
//   best   grasptune's defaults (BankTrainOptions())
//   paper  the paper's exact configuration: every departure below switched off
//   no-<departure>  best with that one departure switched off (the ablation)
//   paper+<departure>  paper with that one departure switched on (not listed
//                   by BankPresetNames: which departure alone rescues paper)
// The departures of `best` from the paper, each one named, so the report and
// README can list them and an ablation can switch them off one at a time.
#include <string>
#include <vector>

#include "bank/bank_training.h"

namespace grasptune {

struct PaperDeparture {
  std::string name;   // short label, e.g. "mdn-select-estimate"
  std::string ours;   // what `best` does
  std::string paper;  // what the paper does (and `paper` does)
  void (*revert)(BankTrainOptions&);  // switches this departure off
};

const std::vector<PaperDeparture>& PaperDepartures();
const std::vector<std::string>& BankPresetNames();  // {"best", "paper", "no-<departure>"...}
// A listed name or paper+<departure>.
bool IsBankPreset(const std::string& name);
// Throws Error naming the known presets when `name` is unknown.
BankTrainOptions BankPreset(const std::string& name);

}  // namespace grasptune
