#pragma once
// CPU z-buffer rasterizer for gray hand images: perspective camera orbiting the
// hand, Lambertian plus ambient shading, light at the camera, black background,
// supersampled anti-aliasing, 8-bit gray output.
#include <Eigen/Geometry>

#include "hand/hand_model.h"
#include "hand/mesh.h"
#include "util/image.h"

namespace grasptune {

// Viewpoint about the hand: azimuth 0 faces the palm, positive azimuth towards
// the thumb side, orbiting about the finger axis; elevation tilts the camera
// towards the fingertips (positive) or the wrist.
struct View {
  double azimuth_deg = 0;
  double elevation_deg = 0;
};

struct RenderOptions {
  int width = 98;   // the paper's 135x98 images are 98 wide, 135 high
  int height = 135;
  double fov_deg = 26;      // vertical field of view
  double distance_m = 0.55;
  int supersample = 3;      // samples per pixel per axis
  double ambient = 0.15;
  bool IsValid(std::string* error) const;
};

// The camera for a view is fixed (the wrist does not move), set from the hand's
// rest pose: it looks at a pivot between the wrist and the fingertips.
class Renderer {
 public:
  Renderer(const HandModel& hand, const RenderOptions& options);
  const RenderOptions& options() const { return options_; }
  // Renders the mesh (and optionally a second mesh, e.g. the grasped object).
  GrayImage Render(const TriangleMesh& mesh, const View& view,
                   const TriangleMesh* extra = nullptr) const;

 private:
  RenderOptions options_;
  Eigen::Vector3f pivot_, up_, palm_dir_, thumb_dir_;
};

}  // namespace grasptune
