#include "dataset/generator.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "grasp/grasp_class.h"
#include "grasp/sampling.h"
#include "hand/hand_model.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/progress.h"
#include "util/random_bits.h"
#include "util/version.h"

namespace grasptune {

uint64_t ActionSeed(uint64_t seed, const std::string& class_name, int action_index) {
  uint64_t h = SplitMix64(seed);
  for (unsigned char c : class_name) h = SplitMix64(h ^ c);
  return SplitMix64(h ^ (uint64_t(action_index) << 1 | 1));
}

std::string ViewPlanToString(GenerateOptions::ViewPlan p) {
  switch (p) {
    case GenerateOptions::ViewPlan::kGrid: return "grid";
    case GenerateOptions::ViewPlan::kJittered: return "jittered";
    case GenerateOptions::ViewPlan::kRandom: return "random";
  }
  return "grid";
}

GenerateOptions::ViewPlan StringToViewPlan(const std::string& s) {
  for (auto p : {GenerateOptions::ViewPlan::kGrid, GenerateOptions::ViewPlan::kJittered,
                 GenerateOptions::ViewPlan::kRandom})
    if (ViewPlanToString(p) == s) return p;
  Fail("unknown view plan '{}' (known: grid, jittered, random)", s);
}

std::vector<View> ActionViews(const GenerateOptions& options, uint64_t action_seed) {
  using Plan = GenerateOptions::ViewPlan;
  std::vector<View> views;
  // Its own stream: the action's draws are untouched.
  std::mt19937_64 rng(SplitMix64(action_seed ^ 0x76696577706c616eULL));
  if (options.view_plan == Plan::kRandom) {
    const auto [lo, hi] = std::minmax_element(options.azimuths_deg.begin(), options.azimuths_deg.end());
    for (int k = 0; k < options.random_views; ++k) {
      double az = 0;
      bool clear = false;
      // IsValid checked that such azimuths exist; 10,000 tries miss an
      // interval of 1% of the range with probability 1e-44.
      for (int tries = 0; tries < 10000 && !clear; ++tries) {
        az = Uniform(rng, *lo, *hi);
        clear = std::all_of(options.azimuths_deg.begin(), options.azimuths_deg.end(),
                            [&](double g) { return std::abs(az - g) > options.view_margin_deg; });
      }
      GT_CHECK(clear);
      for (double el : options.elevations_deg) views.push_back({az, el});
    }
    return views;
  }
  for (double az : options.azimuths_deg)
    for (double el : options.elevations_deg) {
      double a = az;
      if (options.view_plan == Plan::kJittered) a += Uniform(rng, -options.view_jitter_deg, options.view_jitter_deg);
      views.push_back({a, el});
    }
  return views;
}

std::vector<RenderVariation> ActionRenderVariations(const GenerateOptions& options, uint64_t action_seed) {
  return ActionVariations(options.augment, options.render.ambient, action_seed,
                          ActionViews(options, action_seed).size());
}

Dataset GenerateDataset(const GenerateOptions& options, GenerateSummary* summary,
                        const std::function<void(long, long)>& progress) {
  std::string why;
  if (!options.IsValid(&why)) Fail("generate: {}", why);
  Stopwatch total_clock;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const HandModel hand = options.hand_path.empty() ? HandModel::LoadDefault()
                                                   : HandModel::Load(options.hand_path);
  const Renderer renderer(hand, options.render);

  const long num_classes = long(options.classes.size()), per_class = options.actions;
  const long num_actions = num_classes * per_class;
  std::vector<std::vector<View>> views(num_actions);  // per action
  std::vector<std::vector<RenderVariation>> variations(num_actions);
  for (long a = 0; a < num_actions; ++a) {
    const uint64_t action_seed = ActionSeed(options.seed, options.classes[a / per_class], int(a % per_class));
    views[a] = ActionViews(options, action_seed);
    variations[a] = ActionVariations(options.augment, options.render.ambient, action_seed, views[a].size());
  }
  const long num_views = long(views.front().size());
  const long num_frames = options.action.frames;
  const long total = num_actions * num_views * num_frames;

  // Phase 1: draw every action from its own seed (independent of threads).
  Stopwatch action_clock;
  std::vector<GraspAction> actions(num_actions);
  std::vector<TriangleMesh> objects(options.render_object ? num_actions : 0);
  ParallelFor(num_actions, threads, [&](long a) {
    const std::string& name = options.classes[a / per_class];
    std::mt19937_64 rng(ActionSeed(options.seed, name, int(a % per_class)));
    actions[a] = GenerateAction(hand, options.table().Get(name, options.action.protocol), options.action, rng);
    GT_CHECK(long(actions[a].frames.size()) == num_frames);
    if (options.render_object) objects[a] = actions[a].object.Tessellate();
  });
  const double action_seconds = action_clock.Seconds();

  Dataset d;
  d.width = options.render.width;
  d.height = options.render.height;
  d.class_names = options.classes;
  for (const auto& n : AngleNames()) d.joint_names.emplace_back(n);
  d.generator_options_json = options.ToJson();
  d.object_shape_names = {ObjectShapeToString(ObjectShape::kSphere), ObjectShapeToString(ObjectShape::kCylinder)};
  d.objects.resize(num_actions);
  for (long a = 0; a < num_actions; ++a) {
    const GraspObject& g = actions[a].object;
    ActionObject& o = d.objects[a];
    o.grasp_class = int32_t(a / per_class);
    o.action = int32_t(a % per_class);
    o.shape = g.shape == ObjectShape::kSphere ? 0 : 1;
    o.size_mm = float(2000 * g.radius);
    o.length_mm = g.shape == ObjectShape::kCylinder ? float(2000 * g.half_length) : 0.f;
    for (int j = 0; j < 3; ++j) o.center_mm[j] = float(1000 * g.center[j]), o.axis[j] = float(g.axis[j]);
  }
  d.seed = options.seed;
  d.version = kVersion;
  d.images.resize(size_t(total) * d.pixels_per_image());
  d.joints.resize(size_t(total) * kNumAngles);
  d.grasp_class.resize(total);
  d.action.resize(total);
  d.frame.resize(total);
  d.view_azimuth_deg.resize(total);
  d.view_elevation_deg.resize(total);

  // Phase 2: pose each frame once and render it from every view, into the slot
  // fixed by the file order (class, action, view, frame).
  Stopwatch render_clock;
  std::atomic<long> done{0};
  std::mutex progress_mu;
  ParallelFor(num_actions * num_frames, threads, [&](long job) {
    thread_local TriangleMesh mesh;
    const long a = job / num_frames, f = job % num_frames;
    const JointAngles& angles = actions[a].frames[f];
    hand.PoseInto(angles, mesh);
    const TriangleMesh* object = options.render_object ? &objects[a] : nullptr;
    for (long v = 0; v < num_views; ++v) {
      const size_t slot = size_t((a * num_views + v) * num_frames + f);
      GrayImage image = renderer.Render(mesh, views[a][v], object, variations[a][v]);
      GT_CHECK(image.width == d.width && image.height == d.height);
      std::copy(image.pixels.begin(), image.pixels.end(),
                d.images.begin() + slot * d.pixels_per_image());
      for (int k = 0; k < kNumAngles; ++k) d.joints[slot * kNumAngles + k] = float(angles[k]);
      d.grasp_class[slot] = int32_t(a / per_class);
      d.action[slot] = int32_t(a % per_class);
      d.frame[slot] = int32_t(f);
      d.view_azimuth_deg[slot] = float(views[a][v].azimuth_deg);
      d.view_elevation_deg[slot] = float(views[a][v].elevation_deg);
    }
    done += num_views;
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mu);  // callers need not be thread-safe
      progress(done.load(), total);
    }
  });

  if (summary) {
    summary->frames = total;
    summary->actions = int(num_actions);
    summary->action_seconds = action_seconds;
    summary->render_seconds = render_clock.Seconds();
    summary->seconds = total_clock.Seconds();
  }
  return d;
}

}  // namespace grasptune
