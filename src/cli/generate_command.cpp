// grasptune generate: the synthetic data set as an HDF5 file.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/cli.h"
#include "dataset/dataset_presets.h"
#include "dataset/generator.h"
#include "grasp/grasp_class.h"
#include "grasp/grasp_table_json.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/progress.h"

namespace grasptune {

namespace {

struct GenerateArgs {
  std::string dataset = "paper";
  std::string classes = "PG,WH";
  std::string views = "-80:20:80";
  std::string elevations = "0";
  std::string size = "98x135";
  std::string output;
  std::string grasp_table;
  std::string scatter = "synergy";
  std::string view_plan = "grid";
  bool augment = false;
  bool quiet = false;
};

std::string ClassHelp() {
  std::string out = "Grasp classes, comma separated. --dataset varied knows:";
  for (const auto& c : GraspClasses()) out += "\n  " + c.name + ": " + c.description;
  out += "\n--dataset paper knows:";
  for (const auto& c : GraspClasses(GraspProtocol::kPaper)) out += "\n  " + c.name + ": " + c.description;
  out += "\n--grasp-table FILE adds classes (or replaces these)";
  return out;
}

// The preset named by --dataset, with every option given on the command line
// taking the place of the preset's value.
GenerateOptions Resolve(const CLI::App& cmd, const GenerateArgs& args, const GenerateOptions& given) {
  GenerateOptions o = DatasetPreset(args.dataset);
  auto has = [&](const char* name) { return cmd.count(name) > 0; };
  if (has("--classes")) o.classes = SplitList(args.classes);
  if (has("--views")) o.azimuths_deg = ParseRange(args.views, "--views");
  if (has("--elevations")) o.elevations_deg = ParseRange(args.elevations, "--elevations");
  if (has("--size")) std::tie(o.render.width, o.render.height) = ParseSize(args.size, "--size");
  if (has("--actions")) o.actions = given.actions;
  if (has("--frames")) o.action.frames = given.action.frames;
  if (has("--seed")) o.seed = given.seed;
  if (has("--hand")) o.hand_path = given.hand_path;
  if (has("--threads")) o.threads = given.threads;
  if (has("--noise-deg")) o.action.sensor_noise_deg = given.action.sensor_noise_deg;
  if (has("--scatter")) o.action.scatter_model = StringToScatterModel(args.scatter);
  if (has("--view-plan")) o.view_plan = StringToViewPlan(args.view_plan);
  if (has("--view-jitter-deg")) o.view_jitter_deg = given.view_jitter_deg;
  if (has("--random-views")) o.random_views = given.random_views;
  if (has("--view-margin-deg")) o.view_margin_deg = given.view_margin_deg;
  if (has("--supersample")) o.render.supersample = given.render.supersample;
  if (has("--render-object")) o.render_object = given.render_object;
  if (args.augment) o.augment = AugmentOptions::Default();
  if (has("--augment-shift-px")) o.augment.shift_px = given.augment.shift_px;
  if (has("--augment-distance")) o.augment.distance = given.augment.distance;
  if (has("--augment-roll-deg")) o.augment.roll_deg = given.augment.roll_deg;
  if (has("--augment-ambient")) o.augment.ambient = given.augment.ambient;
  if (has("--augment-gain")) o.augment.gain = given.augment.gain;
  if (has("--augment-background")) o.augment.background_max = given.augment.background_max;
  if (has("--grasp-table")) o.grasp_table = std::make_shared<const GraspTable>(LoadGraspTable(args.grasp_table));
  return o;
}

void RunGenerate(const GenerateArgs& args, const GenerateOptions& options) {
  // Everything is checked before the (long) generation starts.
  std::string why;
  if (!options.IsValid(&why)) Fail("generate: {}", why);
  CheckWritable(args.output, "output file");

  const long total = long(options.classes.size()) * options.actions * options.action.frames *
                     long(options.azimuths_deg.size() * options.elevations_deg.size());
  ProgressBar bar("generate", total, !args.quiet);
  long shown = 0;
  GenerateSummary summary;
  Dataset data = GenerateDataset(options, &summary, [&](long done, long) {
    bar.Tick(done - shown);
    shown = done;
  });
  bar.Finish();
  Stopwatch write_clock;
  WriteDataset(args.output, data);
  const double write_seconds = write_clock.Seconds();
  const double seconds = summary.seconds + write_seconds;
  std::printf("generate: %s\n", summary.BriefReport().c_str());
  std::printf("generate: wrote %s: %ld frames in %.2f s (writing %.2f s), %.0f frames/s\n",
              args.output.c_str(), summary.frames, seconds, write_seconds,
              seconds > 0 ? summary.frames / seconds : 0.0);
}

}  // namespace

void AddGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Generate the synthetic data set: for each grasp class, --actions reach-to-grasp actions\n"
      "of --frames frames, each rendered from every (azimuth, elevation) view, written as HDF5.\n"
      "Frame order: class, action, view (azimuth, then elevation), frame. --dataset picks the\n"
      "protocol; every other option given overrides that data set's value (the defaults shown\n"
      "are both data sets' own).");
  // A later repetition of an option overrides an earlier one (handy in scripts).
  cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("--dataset", args->dataset,
                  "Data set, paper or varied: paper (the paper's protocol: one 80 mm pen cup pinched (PG) and one 67 mm "
                  "tennis ball wrapped (WH), each grasped --actions times with one person's "
                  "trial-to-trial scatter) or varied (object size and placement drawn per action: "
                  "the harder benchmark)")
      ->capture_default_str();
  cmd->add_option("--classes", args->classes, ClassHelp())->capture_default_str();
  cmd->add_option("--views", args->views,
                  "View azimuths in degrees: start:step:stop (inclusive) or a comma list; 0 faces "
                  "the palm, positive towards the thumb")
      ->capture_default_str();
  cmd->add_option("--elevations", args->elevations,
                  "View elevations in degrees (same syntax as --views)")
      ->capture_default_str();
  cmd->add_option("--actions", options->actions, "Actions per class")->capture_default_str();
  cmd->add_option("--frames", options->action.frames, "Frames per action")->capture_default_str();
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Random seed (same seed, same data)")
      ->capture_default_str();
  cmd->add_option("--hand", options->hand_path,
                  "Skinned glTF hand with WebXR joint names (default: data/hand/right.glb)");
  cmd->add_option("--threads", options->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->add_option("--noise-deg", options->action.sensor_noise_deg,
                  "Gaussian sensor noise added to every recorded angle (degrees)")
      ->capture_default_str();
  cmd->add_option("--scatter", args->scatter,
                  "How each repeat's start and final postures scatter: synergy (along a few postural "
                  "synergies of the grasp, plus 1 degree per angle on its own) or independent (each angle "
                  "on its own, the model of earlier versions)")
      ->check(CLI::IsMember({"synergy", "independent"}))
      ->capture_default_str();
  cmd->add_option("--view-plan", args->view_plan,
                  "Where each action is seen from: grid (every --views x --elevations view), jittered (each grid "
                  "view of each action turned in azimuth by a uniform draw within +-(--view-jitter-deg), one "
                  "camera per action and view) or random (--random-views azimuths per action drawn uniformly "
                  "between the extremes of --views, each at least --view-margin-deg from every listed view). The "
                  "actions are those of the grid data set of the same options and seed.")
      ->check(CLI::IsMember({"grid", "jittered", "random"}))
      ->capture_default_str();
  cmd->add_option("--view-jitter-deg", options->view_jitter_deg, "Half-width of the azimuth jitter (view plan jittered)");
  cmd->add_option("--random-views", options->random_views, "Azimuths per action (view plan random)")
      ->capture_default_str();
  cmd->add_option("--view-margin-deg", options->view_margin_deg,
                  "Least distance of a random azimuth from every listed view (view plan random)")
      ->capture_default_str();
  cmd->add_option("--supersample", options->render.supersample,
                  "Anti-aliasing samples per pixel per axis")
      ->capture_default_str();
  cmd->add_flag("--render-object", options->render_object,
                "Render the grasped object too (off: the hand alone, as in the paper)");
  cmd->add_option("--grasp-table", args->grasp_table,
                  "JSON grasp table (docs/grasp-tables.md; e.g. examples/grasp_tripod.json): its classes "
                  "are added to the built-in ones, or replace those of the same name");
  cmd->add_flag("--augment", args->augment,
                "Render every action, from each of its views, with its own camera jitter, lighting and gray "
                "background, drawn from the seed and fixed over the action's frames (docs/data-engine.md): "
                "shift 6 px, distance 0.08, roll 8 deg, ambient 0.05, gain 0.2, background 40; the --augment-* "
                "options below set one bound each (0: that draw off)");
  const AugmentOptions off;
  cmd->add_option("--augment-shift-px", options->augment.shift_px,
                  "The hand moves by a uniform draw within +-this many pixels in x and in y")
      ->default_str(fmt::format("{}", off.shift_px));
  cmd->add_option("--augment-distance", options->augment.distance,
                  "The camera distance times a uniform draw within 1 +- this")
      ->default_str(fmt::format("{}", off.distance));
  cmd->add_option("--augment-roll-deg", options->augment.roll_deg,
                  "The camera rolls about its viewing axis by a uniform draw within +-this")
      ->default_str(fmt::format("{}", off.roll_deg));
  cmd->add_option("--augment-ambient", options->augment.ambient,
                  "The ambient share of the shading (0.15) plus a uniform draw within +-this")
      ->default_str(fmt::format("{}", off.ambient));
  cmd->add_option("--augment-gain", options->augment.gain,
                  "Every shade times a uniform draw within 1 +- this (the light's strength)")
      ->default_str(fmt::format("{}", off.gain));
  cmd->add_option("--augment-background", options->augment.background_max,
                  "The background's gray level, uniform in 0..this")
      ->default_str(fmt::format("{}", off.background_max));
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  cmd->add_option("-o,--output", args->output, "Output HDF5 file")->required();
  cmd->callback([cmd, args, options] { RunGenerate(*args, Resolve(*cmd, *args, *options)); });
}

}  // namespace grasptune
