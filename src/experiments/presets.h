#pragma once
// Named configurations of the action-tuned bank's training:
//   best   grasptune's defaults (BankTrainOptions())
//   paper  the paper's configuration: every departure below switched off but
//          those marked `in_paper` (one: a linear skip-layer path in each
//          module's inverse model, fitted on that module's frames only;
//          without it the MDN alone is barely better than the mean pose)
//   paper-strict  every departure switched off: the MDN alone
//   no-<departure>  best with that one departure switched off (the ablation)
//   paper+<departure>  paper with that one departure switched on as well (not
//                   listed by BankPresetNames; for the departures not in paper)
//   no-<a>+no-<b>...  best with each of those departures switched off (not
//                   listed; e.g. best as it was before two departures came)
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
  // Kept in preset `paper` (a named departure that remains there too).
  bool in_paper = false;
};

const std::vector<PaperDeparture>& PaperDepartures();
const std::vector<std::string>& BankPresetNames();  // {"best", "paper", "paper-strict", "no-<departure>"...}
// A listed name, paper+<departure> or no-<a>+no-<b>...
bool IsBankPreset(const std::string& name);
// Throws Error naming the known presets when `name` is unknown.
BankTrainOptions BankPreset(const std::string& name);

}  // namespace grasptune
