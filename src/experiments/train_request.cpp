#include "experiments/train_request.h"

#include "experiments/presets.h"
#include "nn/optimizer.h"
#include "util/error.h"

namespace grasptune {

std::string CommandLineOptionName(std::string_view field) {
  std::string out = "--";
  for (char c : field) out += c == '_' ? '-' : c;
  return out;
}

BankSpec ToBankSpec(const TrainRequest& r, const OptionNamer& namer) {
  auto name = [&](std::string_view field) { return namer ? namer(field) : std::string(field); };
  BankSpec spec;
  spec.classes = r.classes;
  spec.views = r.views;
  spec.elevation = r.elevation;
  spec.split = SplitOptions{r.split_train, r.split_validation, r.split_test};
  spec.seed = r.seed;
  spec.components = r.components;
  spec.features = r.features;
  spec.train = BankPreset(r.preset);
  spec.train.threads = r.threads;
  if (r.quick) spec.train.UseQuickGrid();
  if (r.mdn_iterations > 0) spec.train.mdn.optimizer_options.max_iterations = r.mdn_iterations;
  if (r.mlp_iterations > 0) spec.train.mlp.optimizer_options.max_iterations = r.mlp_iterations;
  if (!r.mdn_hidden.empty()) spec.train.mdn_hidden = r.mdn_hidden;
  if (!r.mdn_kernels.empty()) spec.train.mdn_kernels = r.mdn_kernels;
  if (!r.mlp_hidden.empty()) spec.train.mlp_hidden = r.mlp_hidden;
  if (!r.mdn_optimizer.empty()) spec.train.mdn.optimizer = StringToOptimizerType(r.mdn_optimizer);
  if (r.mdn_patience >= 0) spec.train.mdn.optimizer_options.patience = r.mdn_patience;
  if (r.mlp_patience >= 0) spec.train.mlp.optimizer_options.patience = r.mlp_patience;
  if (!r.mdn_select.empty()) {
    if (r.mdn_select != "estimate" && r.mdn_select != "likelihood")
      Fail("{}: expected 'estimate' or 'likelihood', got '{}'", name("mdn_select"), r.mdn_select);
    spec.train.select_mdn_by_estimate = r.mdn_select == "estimate";
  }
  if (!r.mdn_skip.empty()) {
    try {
      spec.train.mdn_skip = SkipPathFromString(r.mdn_skip);
    } catch (const Error& e) {
      Fail("{}: {}", name("mdn_skip"), e.what());
    }
    // The MDN alone needs the longer patience (as preset paper has it).
    if (spec.train.mdn_skip == SkipPath::kNone && r.mdn_patience < 0)
      spec.train.mdn.optimizer_options.patience = kLongMdnPatience;
  }
  std::string why;
  if (!spec.IsValid(&why)) Fail("train: {}", why);
  return spec;
}

}  // namespace grasptune
