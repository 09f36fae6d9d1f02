#include "experiments/presets.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/error.h"

namespace grasptune {

const std::vector<PaperDeparture>& PaperDepartures() {
  // Not departures: the grid (H 5,7,9; K 3..10; L 5,7,9 as Table 1), the
  // forward model's RProp and its selection by validation error, SCG for the
  // MDN (the paper names no optimizer; Netlab's default), the iteration cap
  // and early-stopping patience (the paper states neither). The FE is PCA by
  // eigen-decomposition, which spans the same subspace as the paper's linear
  // autoassociative network.
  static const TrainOptions plain;  // TrainOptions defaults: the plain MDN
  static const std::vector<PaperDeparture> list = {
      {"mdn-select-estimate", "MDN grid point with the lowest validation error of its estimate",
       "MDN grid point with the highest validation likelihood",
       [](BankTrainOptions& o) { o.select_mdn_by_estimate = false; }},
      {"mdn-stop-estimate", "MDN early stopping on the validation error of its estimate",
       "early stopping (if any) on the validation likelihood, the training error function",
       [](BankTrainOptions& o) { o.mdn.validate_estimate = plain.validate_estimate; }},
      {"mdn-shared-input-scale", "one scale for all MDN inputs (their relative variances kept)",
       "each input standardised on its own", [](BankTrainOptions& o) { o.mdn.shared_input_scale = plain.shared_input_scale; }},
      {"mdn-shared-skip",
       "the skip path fitted on the pooled training frames of all modules, each module's own ridge fit shrunk "
       "towards it",
       "each module's skip path fitted on its own frames only (the paper trains each module on its view's data only)",
       [](BankTrainOptions& o) {
         if (o.mdn_skip == SkipPath::kShared) o.mdn_skip = SkipPath::kModule;
       }},
      {"mdn-linear-skip",
       "inverse model with a linear skip-layer path (a ridge map from the features to the pose) whose residual the "
       "MDN models (early-stopping patience 50); kept in preset paper: the MDN alone on five training actions is "
       "barely better than the mean pose",
       "the MDN alone (and the MDN's early-stopping patience back to 200 iterations)",
       [](BankTrainOptions& o) {
         o.mdn_skip = SkipPath::kNone;
         o.mdn.optimizer_options.patience = kLongMdnPatience;
       },
       true},
      {"mdn-sigma-floor", "kernel widths floored at 0.3 (standardised target units)",
       "no floor beyond numerical safety (1e-3)", [](BankTrainOptions& o) { o.mdn.sigma_floor = plain.sigma_floor; }},
      {"frame-normalisation",
       "every frame (training and estimation) brought to a canonical framing and intensity before features: the "
       "hand's largest bright region against the border's background level gives the centre and scale "
       "(resampled bilinearly) and its gray levels are matched by rank onto canonical quantiles",
       "raw frames", [](BankTrainOptions& o) { o.normalization.enabled = false; }},
      {"photometric-augmentation",
       "training and validation frames changed at random before the normalisation, each drawn per frame from the "
       "seed: half blurred (Gaussian, sigma 0.3-1.0 px), half given sensor noise (sd 0-8 gray levels), a third "
       "brightened (gain 1-1.25, clipped at 255)",
       "the frames as rendered", [](BankTrainOptions& o) { o.augmentation.enabled = false; }},
      {"features-50", "50 features (D) unless the run sets D: more of the hand's shape once the framing is taken out",
       "D = 30", [](BankTrainOptions& o) { o.default_components = 30; }},
  };
  return list;
}

const std::vector<std::string>& BankPresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"best", "paper", "paper-strict"};
    for (const auto& d : PaperDepartures()) n.push_back("no-" + d.name);
    return n;
  }();
  return names;
}

namespace {

// The departures named by "no-<a>+no-<b>..." (at least two, each once);
// empty when `name` is not of that form.
std::vector<const PaperDeparture*> SwitchedOff(const std::string& name) {
  std::vector<const PaperDeparture*> off;
  size_t at = 0;
  while (at <= name.size()) {
    const size_t end = std::min(name.find('+', at), name.size());
    const std::string part = name.substr(at, end - at);
    const PaperDeparture* found = nullptr;
    for (const auto& d : PaperDepartures())
      if (part == "no-" + d.name) found = &d;
    if (!found || std::find(off.begin(), off.end(), found) != off.end()) return {};
    off.push_back(found);
    at = end + 1;
  }
  if (off.size() < 2) return {};
  return off;
}

}  // namespace

bool IsBankPreset(const std::string& name) {
  if (!SwitchedOff(name).empty()) return true;
  for (const auto& n : BankPresetNames())
    if (n == name) return true;
  for (const auto& d : PaperDepartures())
    if (!d.in_paper && name == "paper+" + d.name) return true;
  return false;
}

BankTrainOptions BankPreset(const std::string& name) {
  BankTrainOptions o;
  if (name == "best") return o;
  if (name == "paper" || name == "paper-strict") {
    for (const auto& d : PaperDepartures())
      if (!d.in_paper || name == "paper-strict") d.revert(o);
    return o;
  }
  for (const auto& d : PaperDepartures())
    if (name == "no-" + d.name) {
      d.revert(o);
      return o;
    }
  if (const auto off = SwitchedOff(name); !off.empty()) {
    for (const PaperDeparture* d : off) d->revert(o);
    return o;
  }
  for (const auto& kept : PaperDepartures())
    if (!kept.in_paper && name == "paper+" + kept.name) {
      for (const auto& d : PaperDepartures())
        if (&d != &kept && !d.in_paper) d.revert(o);
      return o;
    }
  Fail("unknown preset '{}' (known: {}, paper+<departure> or no-<departure>+no-<departure>...)", name, fmt::join(BankPresetNames(), ", "));
}

}  // namespace grasptune
