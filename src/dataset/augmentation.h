#pragma once
// Training frames that differ as camera frames do (issue: robustness to
// framing): each action, from each of its views, is rendered with its own
// camera jitter (a pan that moves the hand in the frame, a change of
// distance, a roll about the viewing axis), its own lighting (ambient share
// and light strength) and its own gray background level, fixed over the
// action's frames as one camera recording one action would be. The draws
// come from their own stream of the action's seed, so the actions (angles,
// objects, views) are those of the plain data set of the same options and
// seed, and the bytes do not depend on the thread count.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/renderer.h"

namespace grasptune {

struct AugmentOptions {
  double shift_px = 0;      // the hand moves by U(-s, s) output pixels in x and, drawn apart, in y
  double distance = 0;      // the camera distance times U(1 - d, 1 + d)
  double roll_deg = 0;      // the camera rolls by U(-r, r) degrees
  double ambient = 0;       // the ambient share is the render's plus U(-a, a)
  double gain = 0;          // the light's strength times U(1 - g, 1 + g)
  int background_max = 0;   // the background's gray level, uniform in 0..background_max
  // Nothing drawn: the plain renders (and the data set's options JSON
  // without an "augment" record, so older cache keys stay).
  bool enabled() const;
  // Bounds that keep the hand in a 98 x 135 frame and the shading sane;
  // `base_ambient` is the render options' ambient (ambient +- a stays in [0, 1]).
  bool IsValid(double base_ambient, std::string* error) const;
  nlohmann::json ToJson() const;
  // The record ToJson wrote (a data set file's options "augment"); absent
  // keys are 0. Throws Error naming `source` for a record that is not one.
  static AugmentOptions FromJson(const nlohmann::json& j, const std::string& source);
  // What `generate --augment` sets: shifts of 6 px, distance +-8%, roll
  // +-8 degrees, ambient +-0.05, gain +-20%, background up to 40.
  static AugmentOptions Default();
};

// One variation per view of an action (in the order of its views), drawn
// from the stream of `action_seed`; plain variations when not enabled.
std::vector<RenderVariation> ActionVariations(const AugmentOptions& options, double base_ambient,
                                              uint64_t action_seed, size_t views);

}  // namespace grasptune
