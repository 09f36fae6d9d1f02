// Frames per second of the renderer on the default hand at the paper's size,
// alone and together with skinning (the per-frame cost of data generation).
#include <benchmark/benchmark.h>

#include "hand/hand_model.h"
#include "render/renderer.h"

namespace grasptune {
namespace {

const HandModel& BenchHand() {
  static const HandModel hand = HandModel::LoadDefault();
  return hand;
}

// A mid-grasp posture: partly closed digits give a typical mix of small,
// overlapping triangles.
JointAngles GraspPose() {
  JointAngles a;
  a << 11, 35, 15, 47, 33, 44, 3, 35, 42, 0, 36, 43, 3, 40, 48, 8;
  return a;
}

const double kAzimuths[] = {-80, -60, -40, -20, 0, 20, 40, 60, 80};

// Arg: supersample factor.
void BM_RenderFrame(benchmark::State& state) {
  RenderOptions options;
  options.supersample = int(state.range(0));
  Renderer renderer(BenchHand(), options);
  const TriangleMesh mesh = BenchHand().Pose(GraspPose());
  int view = 0;
  for (auto _ : state) {
    GrayImage img = renderer.Render(mesh, {kAzimuths[view], 0});
    benchmark::DoNotOptimize(img.pixels.data());
    view = (view + 1) % 9;
  }
  state.SetItemsProcessed(state.iterations());  // items/s = frames/s
}
BENCHMARK(BM_RenderFrame)->Arg(1)->Arg(2)->Arg(3)->Arg(4);

void BM_PoseAndRender(benchmark::State& state) {
  Renderer renderer(BenchHand(), RenderOptions{});
  TriangleMesh mesh;
  JointAngles angles = GraspPose();
  int view = 0;
  for (auto _ : state) {
    angles[kIndexMcp] = 20 + view;  // a new posture every frame, as in an action
    BenchHand().PoseInto(angles, mesh);
    GrayImage img = renderer.Render(mesh, {kAzimuths[view], 0});
    benchmark::DoNotOptimize(img.pixels.data());
    view = (view + 1) % 9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseAndRender);

}  // namespace
}  // namespace grasptune
