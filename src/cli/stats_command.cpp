// grasptune stats: do the data set's actions look like human grasping?
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/cli.h"
#include "dataset/dataset.h"
#include "dataset/stats.h"
#include "grasp/action.h"
#include "hand/hand_model.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace grasptune {

namespace {
struct StatsArgs {
  std::string input, json, hand;
};

void RunStats(const StatsArgs& args) {
  if (!args.json.empty()) CheckWritable(args.json, "stats JSON file");
  const Dataset data = ReadDataset(args.input);
  // Aperture is measured on the skin of the posed hand, as the generator does.
  const HandModel hand = args.hand.empty() ? HandModel::LoadDefault() : HandModel::Load(args.hand);
  const DatasetStats stats = ComputeDatasetStats(
      data, [&](const JointAngles& a) { return GripApertureMm(hand, a); });
  std::printf("stats: %s: %zu frames, %d actions\n", args.input.c_str(), data.size(),
              stats.overall.actions);
  std::printf("Final-posture synergies (share of variance; Santello 1998: PC1+PC2 > 0.80) and\n"
              "time of peak grip aperture as a fraction of movement time (Jeannerod: 0.60-0.75):\n");
  std::printf("%s", stats.Table().c_str());
  if (!args.json.empty()) {
    WriteFileAtomic(args.json, stats.ToJson());
    std::printf("stats: wrote %s\n", args.json.c_str());
  }
}
}  // namespace

void AddStatsCommand(CLI::App& app) {
  auto args = std::make_shared<StatsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stats",
      "Postural-synergy variance of the final postures (first two principal components) and\n"
      "time of peak grip aperture, per class and overall.");
  // A later repetition of an option overrides an earlier one (handy in scripts).
  cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("input", args->input, "Data set file (HDF5)")->required();
  cmd->add_option("--json", args->json, "Also write the figures as JSON to this file");
  cmd->add_option("--hand", args->hand,
                  "Hand model used to measure grip aperture (default: data/hand/right.glb)");
  cmd->callback([args] { RunStats(*args); });
}

}  // namespace grasptune
