#include "render/renderer.h"

#include "render/rasterizer.h"
#include "util/error.h"

namespace grasptune {

namespace {

const RenderOptions& Checked(const RenderOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) Fail("invalid render options: {}", why);
  return options;
}

// Render() runs on several threads at once; each keeps its own buffers so a
// call allocates nothing but the returned image once warm.
struct Scratch {
  VertexScratch vertices;
  SampleBuffer samples;
};
thread_local Scratch t_scratch;

// Meshes come from our own stages, but an object mesh may be user-supplied:
// refuse one that would index out of range instead of crashing.
void CheckMesh(const TriangleMesh& mesh, const char* what) {
  const int nv = mesh.num_vertices();
  if (mesh.normals.cols() != nv)
    Fail("render: {} mesh has {} normals for {} vertices", what, mesh.normals.cols(), nv);
  if (mesh.num_triangles() > 0 && (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= nv))
    Fail("render: {} mesh has a triangle index outside 0..{}", what, nv - 1);
}

}  // namespace

Renderer::Renderer(const HandModel& hand, const RenderOptions& options)
    : options_(Checked(options)), frame_(OrbitFrameFromHand(hand)) {}

Renderer::Renderer(const OrbitFrame& frame, const RenderOptions& options)
    : options_(Checked(options)), frame_(frame) {}

Camera Renderer::CameraFor(const View& view, const RenderVariation& variation) const {
  return MakeOrbitCamera(frame_, view, options_, 1, variation);
}

GrayImage Renderer::Render(const TriangleMesh& mesh, const View& view, const TriangleMesh* extra,
                           const RenderVariation& variation) const {
  CheckMesh(mesh, "hand");
  if (extra) CheckMesh(*extra, "extra");
  const int ss = options_.supersample;
  const Camera camera = MakeOrbitCamera(frame_, view, options_, ss, variation);
  Scratch& s = t_scratch;
  s.samples.Reset(camera.width, camera.height);
  RasterOptions raster;
  raster.ambient = float(variation.ambient >= 0 ? variation.ambient : options_.ambient);
  raster.cull_backfaces = options_.cull_backfaces;
  RasterizeMesh(mesh, camera, raster, s.vertices, s.samples);
  if (extra) RasterizeMesh(*extra, camera, raster, s.vertices, s.samples);
  return Resolve(s.samples, ss, float(variation.gain), variation.background);
}

}  // namespace grasptune
