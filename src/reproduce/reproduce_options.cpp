#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "dataset/dataset_presets.h"
#include "experiments/baseline.h"
#include "experiments/presets.h"
#include "grasp/grasp_table_json.h"
#include "reproduce/reproduce_parts.h"

namespace grasptune {

bool IsValid(const ReproduceOptions& o, std::string* error) {
  auto fail = [&](std::string why) {
    if (error) *error = std::move(why);
    return false;
  };
  if (o.repeats < 1) return fail(fmt::format("repeats must be at least 1, got {}", o.repeats));
  if (o.actions < 0) return fail(fmt::format("actions must be positive (0: the preset's), got {}", o.actions));
  if (o.frames < 0) return fail(fmt::format("frames must be positive (0: the preset's), got {}", o.frames));
  if (o.threads < 0) return fail(fmt::format("threads must be 0 (every core) or positive, got {}", o.threads));
  if (o.scatter != "synergy" && o.scatter != "independent")
    return fail(fmt::format("scatter must be 'synergy' or 'independent', got '{}'", o.scatter));
  if (o.out.empty()) return fail("no output folder given");
  if (o.cache.empty()) return fail("no cache folder given");
  std::string why;
  if (!SplitOf(o).IsValid(&why)) return fail("split: " + why);
  return true;
}

SplitOptions SplitOf(const ReproduceOptions& o) { return {o.split_train, o.split_validation, o.split_test}; }

std::vector<MethodSpec> ReproduceMethods(const ReproduceOptions& options) {
  std::vector<std::string> presets;
  for (const auto& p : options.presets) {
    if (p != "ablation") {
      presets.push_back(p);
      continue;
    }
    presets.push_back("best");  // best, paper, and best with each departure switched off
    for (const auto& n : BankPresetNames())
      if (n != "best") presets.push_back(n);
  }
  if (presets.empty()) Fail("presets: no preset given (known: {})", fmt::join(BankPresetNames(), ", "));
  for (const auto& p : presets) BankPreset(p);  // throws on an unknown name
  const std::vector<std::string> names = options.methods.empty() ? MethodNames() : options.methods;
  std::vector<MethodSpec> out;
  for (const auto& n : names) {
    if (n == "action-tuned") {
      for (const auto& p : presets) out.push_back({n, p});
    } else {
      MakeBaseline(n);  // throws on an unknown name
      out.push_back({n, "best"});
    }
  }
  return out;
}

GenerateOptions ReproduceDatasetOptions(const std::string& name, const ReproduceOptions& options) {
  GenerateOptions g = DatasetPreset(name);
  g.seed = options.seed;
  g.threads = options.threads;
  if (!options.hand.empty()) g.hand_path = options.hand;
  if (!options.views.empty()) g.azimuths_deg = options.views;
  if (options.actions > 0) g.actions = options.actions;
  if (options.frames > 0) g.action.frames = options.frames;
  g.action.scatter_model = StringToScatterModel(options.scatter);
  if (!options.grasp_table.empty())
    g.grasp_table = std::make_shared<const GraspTable>(LoadGraspTable(options.grasp_table));
  std::string why;
  if (!g.IsValid(&why)) Fail("reproduce: data set '{}': {}", name, why);
  return g;
}

}  // namespace grasptune
