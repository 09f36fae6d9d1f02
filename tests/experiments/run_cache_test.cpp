// The cache of finished reproduce runs: a run read back is the run written,
// bit for bit; its key changes with everything that determines the run and
// not with the thread count; a run of one method alone equals the same
// method's run beside the others (what reusing part of a repeat relies on).
#include "experiments/run_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dataset/generator.h"
#include "util/atomic_file.h"
#include "util/loaded_objects.h"
#include "util/error.h"
#include "util/json_text.h"
#include "../common/test_support.h"
#include "../common/small_dataset.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

struct CacheFixture {
  Dataset data;
  ExperimentSpec spec;
  ProtocolOptions options;
  std::vector<MethodRun> runs;  // every method, repeat 1
  CacheFixture() {
    data = GenerateDataset(test_support::SmallDatasetOptions({0, 20}, 6, 8, 5));
    spec = ExperimentsForViews({0, 20}, {"PG", "WH"}).front();
    options.repeats = 2;
    options.seed = 11;
    options.split = SplitOptions{2, 1, 3};
    options.components = 8;
    options.quick = true;
    runs = RunRepeat(data, "small set", spec, options, 1);
  }
};

const CacheFixture& SharedCacheRuns() {
  static const CacheFixture f;
  return f;
}

const MethodRun& RunOf(const std::string& method, const std::string& preset = "best") {
  for (const MethodRun& r : SharedCacheRuns().runs)
    if (r.method == MethodSpec{method, preset}) return r;
  throw std::runtime_error("no run of " + method);
}

// ROBUST's perturbed metrics come back as written.
TEST(RunCache, PerturbedMetricsRoundTrip) {
  MethodRun run = RunOf("action-tuned");
  run.perturbed.push_back({"shift-x-3", run.groups});
  run.perturbed.back().groups.front().rms += 0.25;
  run.perturbed.push_back({"blur-3x3", run.groups});
  const std::string bytes = SerializeRun(run);
  const MethodRun back = DeserializeRun(bytes, "test");
  ASSERT_EQ(back.perturbed.size(), 2u);
  EXPECT_EQ(back.perturbed[0].perturbation, "shift-x-3");
  EXPECT_EQ(back.perturbed[1].perturbation, "blur-3x3");
  ASSERT_EQ(back.perturbed[0].groups.size(), run.groups.size());
  EXPECT_EQ(back.perturbed[0].groups.front().rms, run.groups.front().rms + 0.25);
  EXPECT_EQ(back.perturbed[1].groups.front().esel_pct, run.groups.front().esel_pct);
  EXPECT_EQ(SerializeRun(back), bytes);
  EXPECT_NE(bytes, SerializeRun(RunOf("action-tuned")));
}

TEST(RunCache, ARunReadBackIsTheRunWritten) {
  for (const MethodRun& run : SharedCacheRuns().runs) {
    SCOPED_TRACE(run.method.Label());
    const std::string bytes = SerializeRun(run);
    const MethodRun back = DeserializeRun(bytes, "test");
    EXPECT_EQ(SerializeRun(back), bytes);
    EXPECT_EQ(back.method, run.method);
    EXPECT_EQ(back.repeat, run.repeat);
    EXPECT_EQ(back.seed, run.seed);
    EXPECT_EQ(DumpJson(back.split.ToJson()), DumpJson(run.split.ToJson()));
    EXPECT_EQ(back.rows, run.rows);
    EXPECT_EQ(back.selects, run.selects);
    EXPECT_EQ(back.notes, run.notes);
    EXPECT_EQ(back.seconds, run.seconds);
    ASSERT_EQ(back.predictions.size(), run.predictions.size());
    ASSERT_FALSE(run.predictions.empty());
    for (size_t i = 0; i < run.predictions.size(); ++i) {
      const Prediction &a = back.predictions[i], &b = run.predictions[i];
      EXPECT_EQ(a.action, b.action);
      EXPECT_EQ(a.frame, b.frame);
      EXPECT_EQ(a.true_class, b.true_class);
      EXPECT_EQ(a.true_view, b.true_view);
      EXPECT_EQ(a.selected_class, b.selected_class);
      EXPECT_EQ(a.selected_view, b.selected_view);
      EXPECT_TRUE(a.truth == b.truth);
      EXPECT_TRUE(a.estimate == b.estimate);  // exact, not to a tolerance
    }
    ASSERT_EQ(back.groups.size(), run.groups.size());
    for (size_t g = 0; g < run.groups.size(); ++g) {
      EXPECT_EQ(back.groups[g].grasp_class, run.groups[g].grasp_class);
      EXPECT_EQ(back.groups[g].rms, run.groups[g].rms);
      EXPECT_EQ(back.groups[g].enorm_mean, run.groups[g].enorm_mean);
      EXPECT_EQ(back.groups[g].enorm_std, run.groups[g].enorm_std);
      EXPECT_EQ(back.groups[g].esel_pct, run.groups[g].esel_pct);
      EXPECT_TRUE(back.groups[g].joint_rmse == run.groups[g].joint_rmse);
    }
    EXPECT_EQ(back.confusion.true_labels, run.confusion.true_labels);
    EXPECT_EQ(back.confusion.selected_labels, run.confusion.selected_labels);
    EXPECT_EQ(back.confusion.counts, run.confusion.counts);
  }
  // The E_SEL of a selecting method survives, and the empty one of the others.
  EXPECT_TRUE(RunOf("action-tuned").groups.front().esel_pct.has_value());
  EXPECT_FALSE(RunOf("ridge").groups.front().esel_pct.has_value());
}

TEST(RunCache, DamagedBytesAreAnErrorAndAnUnusableFileIsSkipped) {
  const std::string bytes = SerializeRun(RunOf("knn"));
  EXPECT_THROW(DeserializeRun(bytes.substr(0, bytes.size() / 2), "half"), Error);
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a;
  EXPECT_THROW(DeserializeRun(flipped, "flipped"), Error);

  const fs::path dir = test_support::TestTempDir();
  std::string why;
  EXPECT_FALSE(LoadCachedRun(dir / "none.run", &why).has_value());
  EXPECT_TRUE(why.empty());  // absent is not unusable
  SaveCachedRun(dir / "knn.run", RunOf("knn"));
  const auto loaded = LoadCachedRun(dir / "knn.run", &why);
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(SerializeRun(*loaded), bytes);
  WriteFileAtomic(dir / "knn.run", bytes.substr(0, 100));
  EXPECT_FALSE(LoadCachedRun(dir / "knn.run", &why).has_value());
  EXPECT_NE(why.find("knn.run"), std::string::npos) << why;
  fs::remove_all(dir);
}

TEST(RunCache, TheKeyChangesWithWhatDeterminesTheRunOnly) {
  const ProtocolOptions o = SharedCacheRuns().options;
  const RunKey k{"paper", R"({"seed":1})", SharedCacheRuns().spec, MethodSpec{"action-tuned", "best"}, 1, "code 1"};
  const uint64_t base = RunKeyHash(k, o);
  auto differs = [&](RunKey key, ProtocolOptions options) { return RunKeyHash(key, options) != base; };
  RunKey c = k;
  c.dataset = "varied";
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.dataset_options_json = R"({"seed":2})";
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.experiment.test_views = {20};
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.method.preset = "paper";
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.method.method = "soft";
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.repeat = 2;
  EXPECT_TRUE(differs(c, o));
  c = k;
  c.code = "code 2";
  EXPECT_TRUE(differs(c, o));
  ProtocolOptions p = o;
  p.seed = 12;
  EXPECT_TRUE(differs(k, p));
  p = o;
  p.split = SplitOptions{2, 2, 2};
  EXPECT_TRUE(differs(k, p));
  p = o;
  p.quick = !o.quick;
  EXPECT_TRUE(differs(k, p));
  p = o;
  p.features = "hog-pca";
  EXPECT_TRUE(differs(k, p));
  p = o;
  p.components = 9;
  EXPECT_TRUE(differs(k, p));
  // Neither the thread count, nor the number of repeats, nor the other methods of the run.
  p = o;
  p.threads = 3;
  p.repeats = 9;
  p.methods = {MethodSpec{"ridge", "best"}};
  EXPECT_FALSE(differs(k, p));
  EXPECT_NE(RunCacheFileName(k, o).find("paper-DA-TEST-action-tuned-best-r1-"), std::string::npos);
  EXPECT_FALSE(CodeIdentity().empty());
}

// The code identity hashes each object's bytes: a rebuilt library (another
// file content under the same name) is other code, so its runs are computed
// afresh.
TEST(RunCache, CodeIdentityChangesWithAnyLibrarysBytes) {
  const auto dir = test_support::TestTempDir();
  const auto exe = dir / "grasptune", lib = dir / "libgrasptune.so.0.1";
  std::ofstream(exe, std::ios::binary) << "program";
  std::ofstream(lib, std::ios::binary) << "library, first build";
  const std::string first = CodeIdentityOf({exe, lib});
  EXPECT_EQ(CodeIdentityOf({exe, lib}), first);
  EXPECT_NE(first.find(" grasptune:"), std::string::npos) << first;
  EXPECT_NE(first.find(" libgrasptune.so.0.1:"), std::string::npos) << first;
  std::ofstream(lib, std::ios::binary) << "library, rebuilt";
  EXPECT_NE(CodeIdentityOf({exe, lib}), first);
  EXPECT_NE(CodeIdentityOf({exe}), first);
  std::filesystem::remove_all(dir);
  EXPECT_NE(CodeIdentityOf({exe, lib}).find("grasptune:unreadable"), std::string::npos);
}

// This test program's identity covers the program itself (a static build:
// no grasptune library loaded) and never a system library.
TEST(RunCache, TheProcesssObjectsAreTheExecutableAndGrasptunesLibraries) {
  const auto objects = GrasptuneObjects();
  ASSERT_FALSE(objects.empty());
  EXPECT_EQ(objects[0], std::filesystem::canonical("/proc/self/exe"));
  for (const auto& p : objects) EXPECT_EQ(p.filename().string().find("libc."), std::string::npos) << p;
  bool libc = false;
  for (const auto& p : LoadedObjects()) libc = libc || p.filename().string().rfind("libc.so", 0) == 0;
  EXPECT_TRUE(libc) << "LoadedObjects() lists the shared libraries too";
}

TEST(RunCache, AMethodAloneGivesTheSameRunAsBesideTheOthers) {
  // Reusing part of a repeat runs only the missing methods: each must come
  // out as it does in the full repeat.
  const CacheFixture& f = SharedCacheRuns();
  for (const MethodSpec& m : {MethodSpec{"soft", "best"}, MethodSpec{"action-tuned", "paper"}, MethodSpec{"knn", "best"}}) {
    SCOPED_TRACE(m.Label());
    ProtocolOptions alone = f.options;
    alone.methods = {m};
    std::vector<MethodRun> runs = RunRepeat(f.data, "small set", f.spec, alone, 1);
    ASSERT_EQ(runs.size(), 1u);
    MethodRun a = runs.front(), b = RunOf(m.method, m.preset);
    a.seconds = b.seconds = 0;  // timing aside
    EXPECT_EQ(SerializeRun(a), SerializeRun(b));
  }
}

}  // namespace
}  // namespace grasptune
