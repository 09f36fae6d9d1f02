#include "dataset/dataset_subset.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/error.h"

namespace grasptune {
namespace {

// Views are stored as float32: a requested azimuth matches within 1e-3 deg.
bool SameView(double a, double b) { return std::abs(a - b) < 1e-3; }

template <typename T>
std::vector<T> Distinct(const std::vector<T>& values) {
  std::vector<T> v = values;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

Dataset SelectDataset(const Dataset& data, const DatasetSelection& selection, const std::string& source) {
  std::vector<bool> class_kept(data.class_names.size(), selection.classes.empty());
  for (const std::string& name : selection.classes) {
    const auto it = std::find(data.class_names.begin(), data.class_names.end(), name);
    if (it == data.class_names.end())
      Fail("data set '{}' has no grasp class '{}' (classes: {})", source, name, fmt::join(data.class_names, ", "));
    class_kept[size_t(it - data.class_names.begin())] = true;
  }
  const std::vector<float> views = Distinct(data.view_azimuth_deg);
  for (double v : selection.views)
    if (std::none_of(views.begin(), views.end(), [&](float have) { return SameView(have, v); }))
      Fail("data set '{}' has no view {:g} (views: {})", source, v, fmt::join(views, ", "));
  const std::vector<int32_t> actions = Distinct(data.action);
  for (int a : selection.actions)
    if (!std::binary_search(actions.begin(), actions.end(), a))
      Fail("data set '{}' has no action {} (actions: {} to {})", source, a, actions.empty() ? 0 : actions.front(),
           actions.empty() ? 0 : actions.back());

  auto keep = [&](size_t i) {
    if (!class_kept[size_t(data.grasp_class[i])]) return false;
    if (!selection.views.empty() &&
        std::none_of(selection.views.begin(), selection.views.end(),
                     [&](double v) { return SameView(data.view_azimuth_deg[i], v); }))
      return false;
    return selection.actions.empty() ||
           std::find(selection.actions.begin(), selection.actions.end(), data.action[i]) != selection.actions.end();
  };
  std::vector<size_t> rows;
  for (size_t i = 0; i < data.size(); ++i)
    if (keep(i)) rows.push_back(i);
  if (rows.empty()) Fail("data set '{}': the selection keeps no frame", source);

  Dataset out;
  out.width = data.width;
  out.height = data.height;
  out.class_names = data.class_names;
  out.joint_names = data.joint_names;
  out.object_shape_names = data.object_shape_names;
  out.generator_options_json = data.generator_options_json;
  out.seed = data.seed;
  out.version = data.version;
  out.Reserve(rows.size());
  for (size_t i : rows) {
    out.images.insert(out.images.end(), data.image(i), data.image(i) + data.pixels_per_image());
    out.joints.insert(out.joints.end(), data.joints.begin() + i * kNumAngles,
                      data.joints.begin() + (i + 1) * kNumAngles);
    out.grasp_class.push_back(data.grasp_class[i]);
    out.action.push_back(data.action[i]);
    out.frame.push_back(data.frame[i]);
    out.view_azimuth_deg.push_back(data.view_azimuth_deg[i]);
    out.view_elevation_deg.push_back(data.view_elevation_deg[i]);
  }
  // Objects of the (class, action) pairs that keep a frame, in their order.
  for (const ActionObject& o : data.objects) {
    const bool used = std::any_of(rows.begin(), rows.end(), [&](size_t i) {
      return data.grasp_class[i] == o.grasp_class && data.action[i] == o.action;
    });
    if (used) out.objects.push_back(o);
  }
  if (out.objects.empty()) out.object_shape_names.clear();
  out.Validate(source);
  return out;
}

}  // namespace grasptune
