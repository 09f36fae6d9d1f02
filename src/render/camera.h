#pragma once
// The orbit camera: a frame attached to the rest hand (pivot and three axes)
// and, per view, a perspective camera that circles the pivot at a fixed
// distance. Kept apart from the rasterizer so tests and other stages can ask
// where a point lands in the image.
#include <Eigen/Core>

namespace grasptune {

class HandModel;
struct RenderOptions;
struct View;
struct RenderVariation;

// Orthonormal frame the camera orbits in. `up` runs from the wrist towards the
// fingertips, `palm` points out of the palm, `thumb` towards the thumb side.
struct OrbitFrame {
  Eigen::Vector3f pivot = Eigen::Vector3f::Zero();
  Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  Eigen::Vector3f palm = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f thumb = Eigen::Vector3f::UnitX();
};

// The frame of a hand's REST pose. The pivot is the centre of the rest mesh's
// bounding box in the (thumb, up, palm) axes, moved 12 mm towards the palm
// (closing fingers curl that way) and 3 mm towards the thumb; this keeps grasp
// postures inside the frame at every paper view.
OrbitFrame OrbitFrameFromHand(const HandModel& hand);

// A pinhole camera in sample space (the supersampled raster): x right, y down,
// sample centres at integer + 0.5.
struct Camera {
  Eigen::Vector3f eye, right, up, back;  // back: from the pivot towards the eye
  float focal = 0;                       // in samples
  float cx = 0, cy = 0;                  // principal point, in samples
  int width = 0, height = 0;             // raster size, in samples

  // Depth along the viewing direction (positive in front of the camera).
  float Depth(const Eigen::Vector3f& p) const { return back.dot(eye - p); }
  // Sample-space position of a world point in front of the camera.
  Eigen::Vector2f Project(const Eigen::Vector3f& p) const {
    Eigen::Vector3f d = p - eye;
    float z = -back.dot(d);
    return {cx + focal * right.dot(d) / z, cy - focal * up.dot(d) / z};
  }
};

// Throws Error naming the view if elevation is outside (-90, 90) or an angle
// is not finite. `supersample` scales the raster (1 = output pixels). A
// variation moves the principal point (shift), the eye along its axis
// (distance) and turns right and up about the viewing axis (roll).
Camera MakeOrbitCamera(const OrbitFrame& frame, const View& view, const RenderOptions& options,
                       int supersample);
Camera MakeOrbitCamera(const OrbitFrame& frame, const View& view, const RenderOptions& options,
                       int supersample, const RenderVariation& variation);

}  // namespace grasptune
