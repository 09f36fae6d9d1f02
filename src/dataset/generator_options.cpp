#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dataset/generator.h"
#include "grasp/grasp_class.h"
#include "grasp/grasp_table_json.h"
#include "util/json_text.h"

namespace grasptune {

const GraspTable& GenerateOptions::table() const { return grasp_table ? *grasp_table : BuiltinGraspTable(); }

bool GenerateOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  const GraspProtocol protocol = action.protocol;
  const GraspTable& t = table();
  if (classes.empty()) return fail("no grasp classes given (known: " + t.KnownNames(protocol) + ")");
  std::set<std::string> seen;
  for (const auto& name : classes) {
    if (!t.Find(name, protocol))
      return fail(fmt::format("unknown grasp class '{}' for the {} data set (known: {})", name,
                              GraspProtocolToString(protocol), t.KnownNames(protocol)));
    if (!seen.insert(name).second) return fail(fmt::format("grasp class '{}' given twice", name));
  }
  if (azimuths_deg.empty()) return fail("no view azimuths given (empty view range)");
  if (elevations_deg.empty()) return fail("no view elevations given (empty range)");
  for (double a : azimuths_deg)
    if (!(std::isfinite(a) && a >= -180 && a <= 180))
      return fail(fmt::format("view azimuth {} deg: must be in [-180, 180]", a));
  for (double e : elevations_deg)
    if (!(std::isfinite(e) && e >= -89 && e <= 89))
      return fail(fmt::format("view elevation {} deg: must be in [-89, 89]", e));
  if (view_plan == ViewPlan::kJittered && !(view_jitter_deg > 0 && view_jitter_deg <= 45))
    return fail(fmt::format("view jitter {} deg: must be in (0, 45]", view_jitter_deg));
  if (view_plan == ViewPlan::kRandom) {
    if (random_views < 1 || random_views > 100)
      return fail(fmt::format("random views per action {}: must be 1..100", random_views));
    if (!(view_margin_deg >= 0 && view_margin_deg <= 10))
      return fail(fmt::format("view margin {} deg: must be in [0, 10]", view_margin_deg));
    // Some azimuth between the extremes must lie farther than the margin
    // from every listed one.
    std::vector<double> az = azimuths_deg;
    std::sort(az.begin(), az.end());
    bool room = false;
    for (size_t i = 0; i + 1 < az.size(); ++i) room = room || az[i + 1] - az[i] > 2 * view_margin_deg;
    if (!room)
      return fail(fmt::format("random views: no azimuth between {} and {} deg lies {} deg from every listed view",
                              az.front(), az.back(), view_margin_deg));
  }
  if (actions < 1 || actions > 100000)
    return fail(fmt::format("actions per class {}: must be 1..100000", actions));
  std::string why;
  if (!action.IsValid(&why)) return fail(why);
  if (!render.IsValid(&why)) return fail(why);
  if (!augment.IsValid(render.ambient, &why)) return fail(why);
  if (threads < 0) return fail(fmt::format("threads {}: must be 0 (all cores) or more", threads));
  // The whole set is held in memory before it is written.
  const double views_per_action =
      double(view_plan == ViewPlan::kRandom ? size_t(random_views) : azimuths_deg.size()) * elevations_deg.size();
  const double bytes = double(classes.size()) * actions * action.frames * views_per_action * render.width *
                       render.height;
  if (bytes > 32e9)
    return fail(fmt::format("the data set would hold {:.1f} GB of images (limit 32 GB)", bytes / 1e9));
  return true;
}

std::string GenerateOptions::ToJson() const {
  // Everything that changes the data, nothing that does not (threads).
  nlohmann::json j;
  j["classes"] = classes;
  j["azimuths_deg"] = azimuths_deg;
  j["elevations_deg"] = elevations_deg;
  j["actions"] = actions;
  j["frames"] = action.frames;
  j["sensor_noise_deg"] = action.sensor_noise_deg;
  j["dataset"] = GraspProtocolToString(action.protocol);
  j["scatter_model"] = ScatterModelToString(action.scatter_model);
  if (action.protocol == GraspProtocol::kPaper) {
    const TrialScatter& s = action.scatter;
    j["scatter"] = {{"placement_mm", s.placement_mm},           {"peak_aperture_mm", s.peak_aperture_mm},
                    {"peak_time", s.peak_time},                 {"start_flex_deg", s.start_flex_deg},
                    {"final_contact_deg", s.final_contact_deg}, {"final_other_deg", s.final_other_deg}};
    if (action.scatter_model == ScatterModel::kSynergy) j["scatter"]["residual_deg"] = s.residual_deg;
  }
  j["render"] = {{"width", render.width},          {"height", render.height},
                 {"fov_deg", render.fov_deg},      {"distance_m", render.distance_m},
                 {"supersample", render.supersample}, {"ambient", render.ambient}};
  j["render_object"] = render_object;
  // Only off the grid, so that grid data sets (and their cache keys) stay.
  if (view_plan != ViewPlan::kGrid) {
    j["view_plan"] = ViewPlanToString(view_plan);
    if (view_plan == ViewPlan::kJittered) j["view_jitter_deg"] = view_jitter_deg;
    if (view_plan == ViewPlan::kRandom) j["random_views"] = random_views, j["view_margin_deg"] = view_margin_deg;
  }
  // Only when something is drawn, so that plain data sets (and their cache
  // keys) stay.
  if (augment.enabled()) j["augment"] = augment.ToJson();
  j["seed"] = seed;
  j["hand"] = hand_path.empty() ? std::string("default") : hand_path;
  // Only with a user's table, so that the built-in data sets (and their
  // cache keys) stay as they were.
  if (grasp_table) {
    nlohmann::json defs = nlohmann::json::array();
    for (const auto& name : classes)
      if (const GraspClass* g = grasp_table->Find(name, action.protocol)) defs.push_back(GraspClassToJson(*g));
    j["grasp_classes"] = defs;
  }
  return DumpJson(j);
}

std::string GenerateSummary::BriefReport() const {
  return fmt::format("{} frames ({} actions) in {:.2f} s: {:.0f} frames/s (actions {:.2f} s, "
                     "posing and rendering {:.2f} s)",
                     frames, actions, seconds, frames_per_second(), action_seconds,
                     render_seconds);
}

}  // namespace grasptune
