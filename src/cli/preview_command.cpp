// grasptune preview: a labelled PNG contact sheet of a data set's frames.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/cli.h"
#include "reproduce/contact_sheet.h"
#include "dataset/dataset.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace grasptune {

namespace {
struct PreviewArgs {
  std::string input, output;
  ContactSheetOptions sheet;
};

void RunPreview(const PreviewArgs& args) {
  std::string why;
  if (!args.sheet.IsValid(&why)) Fail("preview: {}", why);
  CheckWritable(args.output, "preview image");
  const Dataset data = ReadDataset(args.input);
  ContactSheetSummary summary;
  const RgbImage sheet = MakeContactSheet(data, args.sheet, &summary);
  WritePng(args.output, sheet);
  std::printf("preview: wrote %s (%dx%d): %d rows (class, action) x %d views x %d frames\n",
              args.output.c_str(), sheet.width, sheet.height, summary.rows, summary.view_groups,
              summary.columns);
}
}  // namespace

void AddPreviewCommand(CLI::App& app) {
  auto args = std::make_shared<PreviewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "preview",
      "Write a PNG contact sheet of a data set: one row per sampled (class, action), one\n"
      "column group per sampled viewpoint, the action's frames left to right.");
  // A later repetition of an option overrides an earlier one (handy in scripts).
  cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("input", args->input, "Data set file (HDF5, from 'grasptune generate')")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output PNG file")->required();
  cmd->add_option("--actions", args->sheet.actions, "Actions shown per class")
      ->capture_default_str();
  cmd->add_option("--frames", args->sheet.frames, "Frames shown per action (first to last)")
      ->capture_default_str();
  cmd->add_option("--views", args->sheet.views, "Viewpoints shown (evenly spaced; 0: all)")
      ->capture_default_str();
  cmd->add_option("--scale", args->sheet.scale, "Magnification of each frame")
      ->capture_default_str();
  cmd->callback([args] { RunPreview(*args); });
}

}  // namespace grasptune
