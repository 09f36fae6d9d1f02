#include <cmath>

#include <fmt/format.h>

#include "render/renderer.h"

namespace grasptune {

bool RenderOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (width < 1 || width > 4096 || height < 1 || height > 4096)
    return fail(fmt::format("render size {}x{}: width and height must be 1..4096", width, height));
  if (supersample < 1 || supersample > 8)
    return fail(fmt::format("render supersample {}: must be 1..8", supersample));
  if (!(fov_deg > 0 && fov_deg < 180))
    return fail(fmt::format("render field of view {} deg: must be in (0, 180)", fov_deg));
  if (!(distance_m > 0 && std::isfinite(distance_m)))
    return fail(fmt::format("render camera distance {} m: must be positive and finite", distance_m));
  if (!(ambient >= 0 && ambient <= 1))
    return fail(fmt::format("render ambient {}: must be in [0, 1]", ambient));
  return true;
}

bool RenderVariation::IsPlain() const {
  return shift_x_px == 0 && shift_y_px == 0 && distance_scale == 1 && roll_deg == 0 && ambient < 0 && gain == 1 &&
         background == 0;
}

bool RenderVariation::IsValid(std::string* error) const {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (!(std::isfinite(shift_x_px) && std::isfinite(shift_y_px) && std::abs(shift_x_px) <= 1000 &&
        std::abs(shift_y_px) <= 1000))
    return fail(fmt::format("shift ({}, {}) px: must be finite, at most 1000 px", shift_x_px, shift_y_px));
  if (!(distance_scale >= 0.1 && distance_scale <= 10))
    return fail(fmt::format("distance scale {}: must be in [0.1, 10]", distance_scale));
  if (!(std::isfinite(roll_deg) && std::abs(roll_deg) <= 180))
    return fail(fmt::format("roll {} deg: must be in [-180, 180]", roll_deg));
  if (!(ambient <= 1) || std::isnan(ambient)) return fail(fmt::format("ambient {}: must be at most 1 (< 0: the render options')", ambient));
  if (!(gain >= 0 && gain <= 10)) return fail(fmt::format("gain {}: must be in [0, 10]", gain));
  if (background < 0 || background > 255) return fail(fmt::format("background level {}: must be 0..255", background));
  return true;
}

}  // namespace grasptune
