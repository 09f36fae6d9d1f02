#pragma once
// Z-buffer rasterization of triangle meshes into a supersampled shade buffer,
// and the box filter down to 8-bit gray. Internal to the renderer; separate so
// the inner loops can be tested and benchmarked on their own.
#include <cstdint>
#include <vector>

#include "hand/mesh.h"
#include "render/camera.h"
#include "util/image.h"

namespace grasptune {

// One value per sample. inv_depth = 1 / depth (0: background), so a larger
// value is nearer; 1/depth is affine in screen space, which makes the depth
// test exact for planar triangles. shade is 0 on the background.
struct SampleBuffer {
  int width = 0, height = 0;
  std::vector<float> inv_depth, shade;
  // Bounding rectangle of the samples written since the last Reset (empty if
  // x0 > x1): clearing and resolving only touch this, since the hand covers a
  // fraction of the frame.
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  void Reset(int w, int h);  // all background; keeps capacity
};

struct RasterOptions {
  float ambient = 0.15f;
  bool cull_backfaces = true;  // for closed meshes wound counter-clockwise outside
};

// Per-vertex scratch reused between calls (no allocation once warm).
struct VertexScratch {
  std::vector<int32_t> x, y;  // sample space, 1/16 sample fixed point
  std::vector<float> inv_depth;
  std::vector<uint8_t> ok;  // in front of the camera and inside the guard band
  Eigen::Matrix3Xf normal;  // camera axes (right, up, back); may hold extra columns
};

// Draws `mesh` into `buffer` (which must be camera-sized), depth-tested against
// what is already there. Shading: ambient + (1 - ambient) * |n.l| with the
// normal interpolated from the vertex normals and the light at the eye.
// Triangles with a vertex closer than 1 mm to the eye plane or projecting
// millions of samples away are dropped rather than clipped: the hand and its
// objects never come near the camera.
void RasterizeMesh(const TriangleMesh& mesh, const Camera& camera, const RasterOptions& options,
                   VertexScratch& scratch, SampleBuffer& buffer);

// Averages each supersample x supersample block into one gray pixel: the
// shades times `gain`, and `background` (a gray level) for the block's
// samples that no surface covers.
GrayImage Resolve(const SampleBuffer& buffer, int supersample, float gain = 1, int background = 0);

}  // namespace grasptune
