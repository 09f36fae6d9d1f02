#include "render/camera.h"

#include <cmath>
#include <numbers>

#include "hand/hand_model.h"
#include "render/renderer.h"
#include "util/error.h"

namespace grasptune {

namespace {
// Closing fingers curl towards the palm side and an opening thumb swings out
// sideways, so the rest box centre is not the centre of the grasp postures.
// These shifts were measured on the default hand: over 40 generated actions
// (4 classes, every third frame, azimuths -80..80, elevations -30, 0, 30) the
// hand then keeps at least 1 pixel from every border of a 98 x 135 frame
// (no shift: 24 of 21,600 frames touched the thumb-side border).
constexpr float kPalmShiftM = 0.012f;
constexpr float kThumbShiftM = 0.003f;
}  // namespace

OrbitFrame OrbitFrameFromHand(const HandModel& hand) {
  OrbitFrame f;
  f.up = hand.finger_axis().normalized();
  // Orthogonalise the palm normal against the finger axis so the frame is exact.
  Eigen::Vector3f n = hand.palm_normal();
  f.palm = (n - n.dot(f.up) * f.up).normalized();
  f.thumb = f.up.cross(f.palm);  // right hand: this is the thumb side
  const Eigen::Matrix3Xf& pos = hand.bind_mesh().positions;
  // A left hand has its thumb on the other side: decide from the thumb's skin.
  float side = 0;
  for (int v : hand.DigitVertices(Digit::kThumb)) side += (pos.col(v) - hand.palm_center()).dot(f.thumb);
  if (side < 0) f.thumb = -f.thumb;

  Eigen::Matrix3f axes;
  axes.row(0) = f.thumb.transpose();
  axes.row(1) = f.up.transpose();
  axes.row(2) = f.palm.transpose();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (int i = 0; i < pos.cols(); ++i) {
    Eigen::Vector3f local = axes * pos.col(i);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  GT_CHECK(pos.cols() > 0);
  Eigen::Vector3f centre = 0.5f * (lo + hi);
  f.pivot = axes.transpose() * centre + kPalmShiftM * f.palm + kThumbShiftM * f.thumb;
  return f;
}

Camera MakeOrbitCamera(const OrbitFrame& frame, const View& view, const RenderOptions& options,
                       int supersample) {
  return MakeOrbitCamera(frame, view, options, supersample, RenderVariation{});
}

Camera MakeOrbitCamera(const OrbitFrame& frame, const View& view, const RenderOptions& options,
                       int supersample, const RenderVariation& variation) {
  std::string why;
  if (!variation.IsValid(&why)) Fail("render variation: {}", why);
  if (!std::isfinite(view.azimuth_deg) || !std::isfinite(view.elevation_deg) ||
      std::abs(view.elevation_deg) >= 90)
    Fail("view (azimuth {} deg, elevation {} deg): azimuth must be finite and elevation in (-90, 90)",
         view.azimuth_deg, view.elevation_deg);
  const double deg = std::numbers::pi / 180;
  const double a = view.azimuth_deg * deg, e = view.elevation_deg * deg;
  Eigen::Vector3f horizontal = float(std::cos(a)) * frame.palm + float(std::sin(a)) * frame.thumb;
  Camera c;
  c.back = (float(std::cos(e)) * horizontal + float(std::sin(e)) * frame.up).normalized();
  c.eye = frame.pivot + float(options.distance_m * variation.distance_scale) * c.back;
  // up x back keeps the finger axis pointing up in the image for |e| < 90.
  c.right = frame.up.cross(c.back).normalized();
  c.up = c.back.cross(c.right);
  if (variation.roll_deg != 0) {
    const float cr = float(std::cos(variation.roll_deg * deg)), sr = float(std::sin(variation.roll_deg * deg));
    const Eigen::Vector3f right = cr * c.right + sr * c.up, up = cr * c.up - sr * c.right;
    c.right = right;
    c.up = up;
  }
  c.width = options.width * supersample;
  c.height = options.height * supersample;
  c.focal = float(0.5 * c.height / std::tan(0.5 * options.fov_deg * deg));
  c.cx = float(0.5 * c.width + variation.shift_x_px * supersample);
  c.cy = float(0.5 * c.height + variation.shift_y_px * supersample);
  return c;
}

}  // namespace grasptune
