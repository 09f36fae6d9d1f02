#include "dataset/augmentation.h"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "grasp/sampling.h"
#include "util/error.h"
#include "util/random_bits.h"

namespace grasptune {

bool AugmentOptions::enabled() const {
  return shift_px != 0 || distance != 0 || roll_deg != 0 || ambient != 0 || gain != 0 || background_max != 0;
}

bool AugmentOptions::IsValid(double base_ambient, std::string* error) const {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (!(shift_px >= 0 && shift_px <= 20)) return fail(fmt::format("augment shift {} px: must be in [0, 20]", shift_px));
  if (!(distance >= 0 && distance <= 0.3))
    return fail(fmt::format("augment distance {}: must be in [0, 0.3] (a fraction of the camera distance)", distance));
  if (!(roll_deg >= 0 && roll_deg <= 30)) return fail(fmt::format("augment roll {} deg: must be in [0, 30]", roll_deg));
  if (!(ambient >= 0 && base_ambient - ambient >= 0 && base_ambient + ambient <= 1))
    return fail(fmt::format("augment ambient {}: must be in [0, {}] (the render's ambient {} +- it stays in [0, 1])",
                            ambient, std::min(base_ambient, 1 - base_ambient), base_ambient));
  if (!(gain >= 0 && gain <= 0.5)) return fail(fmt::format("augment gain {}: must be in [0, 0.5]", gain));
  if (background_max < 0 || background_max > 100)
    return fail(fmt::format("augment background {}: must be 0..100 gray levels", background_max));
  return true;
}

nlohmann::json AugmentOptions::ToJson() const {
  return {{"shift_px", shift_px}, {"distance", distance}, {"roll_deg", roll_deg},
          {"ambient", ambient},   {"gain", gain},         {"background_max", background_max}};
}

AugmentOptions AugmentOptions::FromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) Fail("{}: the augment record is not a JSON object", source);
  AugmentOptions a;
  auto number = [&](const char* key, double* to) {
    if (!j.contains(key)) return;
    if (!j[key].is_number()) Fail("{}: augment '{}' is not a number", source, key);
    *to = j[key].get<double>();
  };
  number("shift_px", &a.shift_px);
  number("distance", &a.distance);
  number("roll_deg", &a.roll_deg);
  number("ambient", &a.ambient);
  number("gain", &a.gain);
  if (j.contains("background_max")) {
    if (!j["background_max"].is_number_integer()) Fail("{}: augment 'background_max' is not an integer", source);
    const int64_t b = j["background_max"].get<int64_t>();
    if (b < 0 || b > 255) Fail("{}: augment 'background_max' {} is out of range", source, b);
    a.background_max = int(b);
  }
  return a;
}

AugmentOptions AugmentOptions::Default() {
  AugmentOptions a;
  a.shift_px = 6;
  a.distance = 0.08;
  a.roll_deg = 8;
  a.ambient = 0.05;
  a.gain = 0.2;
  a.background_max = 40;
  return a;
}

std::vector<RenderVariation> ActionVariations(const AugmentOptions& options, double base_ambient,
                                              uint64_t action_seed, size_t views) {
  std::vector<RenderVariation> out(views);
  if (!options.enabled()) return out;
  // Its own stream (as the view plans have theirs): the action's draws are untouched.
  std::mt19937_64 rng(SplitMix64(action_seed ^ 0x6175676d656e7431ULL));
  for (RenderVariation& v : out) {
    // Every draw is made whatever its bound, so that one option's value does
    // not change the others' draws.
    v.shift_x_px = Uniform(rng, -options.shift_px, options.shift_px);
    v.shift_y_px = Uniform(rng, -options.shift_px, options.shift_px);
    v.distance_scale = Uniform(rng, 1 - options.distance, 1 + options.distance);
    v.roll_deg = Uniform(rng, -options.roll_deg, options.roll_deg);
    v.ambient = base_ambient + Uniform(rng, -options.ambient, options.ambient);
    v.gain = Uniform(rng, 1 - options.gain, 1 + options.gain);
    v.background = std::min(options.background_max, int(Uniform01(rng) * (options.background_max + 1)));
  }
  return out;
}

}  // namespace grasptune
