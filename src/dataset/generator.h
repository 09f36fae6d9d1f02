#pragma once
// Generates the synthetic data set: for each class, `actions` reach-to-grasp
// actions, each rendered from every (azimuth, elevation) view.
// Same options and seed give the same bytes whatever the thread count.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dataset/augmentation.h"
#include "dataset/dataset.h"
#include "grasp/action.h"
#include "grasp/grasp_table.h"
#include "render/renderer.h"

namespace grasptune {

struct GenerateOptions {
  std::vector<std::string> classes{"PG", "WH"};
  std::vector<double> azimuths_deg{-80, -60, -40, -20, 0, 20, 40, 60, 80};
  std::vector<double> elevations_deg{0};
  int actions = 20;  // per class
  ActionOptions action;
  RenderOptions render;
  bool render_object = false;
  // Where each action is seen from. kGrid: every (azimuth, elevation) of the
  // lists. kJittered: every grid view of every action offset in azimuth by a
  // draw of U(-view_jitter_deg, view_jitter_deg) (one camera per action and
  // view, fixed over its frames). kRandom: `random_views` azimuths per action
  // drawn uniformly between the smallest and largest of azimuths_deg, each at
  // least view_margin_deg from every one of them (views no module has). The
  // view draws come from their own stream of the action's seed: the actions
  // (angles, objects) are those of the grid data set of the same options.
  enum class ViewPlan { kGrid, kJittered, kRandom };
  ViewPlan view_plan = ViewPlan::kGrid;
  double view_jitter_deg = 0;
  int random_views = 1;
  double view_margin_deg = 2.5;
  // Camera jitter, lighting and background drawn per action and view
  // (dataset/augmentation.h); off by default (the paper's renders).
  AugmentOptions augment;
  uint64_t seed = 1;
  std::string hand_path;  // empty: HandModel::DefaultPath()
  int threads = 0;        // 0: all cores
  // The classes `classes` names: null for the built-in table, else the
  // built-in table merged with a user's file (LoadGraspTable). With a table
  // the definition of every generated class goes into ToJson(), so the data
  // set records what was generated.
  std::shared_ptr<const GraspTable> grasp_table;

  const GraspTable& table() const;  // *grasp_table, or the built-in one
  bool IsValid(std::string* error) const;
  std::string ToJson() const;  // stored in the file; also the cache key
};

struct GenerateSummary {
  long frames = 0;
  int actions = 0;
  double seconds = 0;
  double action_seconds = 0;  // drawing the actions (closing on objects)
  double render_seconds = 0;  // posing and rendering every frame
  double frames_per_second() const { return seconds > 0 ? frames / seconds : 0; }
  std::string BriefReport() const;
};

// `progress(done, total)` is called as frames complete (may be null).
Dataset GenerateDataset(const GenerateOptions& options, GenerateSummary* summary = nullptr,
                        const std::function<void(long, long)>& progress = nullptr);

// The seed of action `action_index` of class `class_name`: a mix of the three,
// so a class's actions are the same whichever other classes are generated.
uint64_t ActionSeed(uint64_t seed, const std::string& class_name, int action_index);

std::string ViewPlanToString(GenerateOptions::ViewPlan p);  // "grid", "jittered", "random"
GenerateOptions::ViewPlan StringToViewPlan(const std::string& s);  // throws Error naming the known plans

// The views of one action under options.view_plan (grid order for kGrid and
// kJittered). `action_seed` is ActionSeed's value for the action.
std::vector<View> ActionViews(const GenerateOptions& options, uint64_t action_seed);
// Their render variations under options.augment (one per view, same order).
std::vector<RenderVariation> ActionRenderVariations(const GenerateOptions& options, uint64_t action_seed);

}  // namespace grasptune
