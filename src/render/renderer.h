#pragma once
// CPU z-buffer rasterizer for gray hand images: perspective camera orbiting the
// hand, Lambertian plus ambient shading, light at the camera, black background,
// supersampled anti-aliasing, 8-bit gray output.
#include <Eigen/Geometry>
#include <string>

#include "hand/hand_model.h"
#include "hand/mesh.h"
#include "render/camera.h"
#include "util/image.h"

namespace grasptune {

// Viewpoint about the hand: azimuth 0 faces the palm, positive azimuth towards
// the thumb side, orbiting about the finger axis; elevation tilts the camera
// towards the fingertips (positive) or the wrist.
struct View {
  double azimuth_deg = 0;
  double elevation_deg = 0;
};

// One render's departures from the fixed camera and light, for training
// frames that differ as camera frames do (GenerateOptions::augment). The
// default is the plain render.
struct RenderVariation {
  double shift_x_px = 0, shift_y_px = 0;  // the image moves by this (output pixels; +x right, +y down)
  double distance_scale = 1;              // the camera's distance from the pivot, times this
  double roll_deg = 0;                    // the camera turned counter-clockwise about its viewing axis: the image turns clockwise
  double ambient = -1;                    // the ambient share of the shade (< 0: RenderOptions::ambient)
  double gain = 1;                        // every shade times this (the light's strength; saturates at 255)
  int background = 0;                     // gray level where no surface is (covered share of a pixel blends)
  bool IsPlain() const;
  bool IsValid(std::string* error) const;
};

struct RenderOptions {
  int width = 98;   // the paper's 135x98 images are 98 wide, 135 high
  int height = 135;
  double fov_deg = 26;      // vertical field of view
  double distance_m = 0.55;
  int supersample = 3;      // samples per pixel per axis
  double ambient = 0.15;
  // Skip faces turned away from the camera: right for closed meshes wound
  // counter-clockwise seen from outside (the hand, the grasp objects).
  bool cull_backfaces = true;
  bool IsValid(std::string* error) const;
};

// The camera for a view is fixed (the wrist does not move), set from the hand's
// rest pose: it looks at a pivot between the wrist and the fingertips.
// Render() is const and thread-safe (scratch buffers are per thread).
class Renderer {
 public:
  // Throws Error if the options are invalid.
  Renderer(const HandModel& hand, const RenderOptions& options);
  // An explicit orbit frame, for meshes that are not a hand (tests, objects).
  Renderer(const OrbitFrame& frame, const RenderOptions& options);
  const RenderOptions& options() const { return options_; }
  const OrbitFrame& frame() const { return frame_; }
  // The camera of a view in OUTPUT pixel units (supersample 1). Throws Error
  // for an invalid view or variation.
  Camera CameraFor(const View& view, const RenderVariation& variation = {}) const;
  // Renders the mesh (and optionally a second mesh, e.g. the grasped object).
  // Throws Error for an invalid view or variation.
  GrayImage Render(const TriangleMesh& mesh, const View& view, const TriangleMesh* extra = nullptr,
                   const RenderVariation& variation = {}) const;

 private:
  RenderOptions options_;
  OrbitFrame frame_;
};

}  // namespace grasptune
