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

}  // namespace grasptune
