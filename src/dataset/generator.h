#pragma once
// Generates the synthetic data set: for each class, `actions` reach-to-grasp
// actions, each rendered from every (azimuth, elevation) view.
// Same options and seed give the same bytes whatever the thread count.
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

}  // namespace grasptune
