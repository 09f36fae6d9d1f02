#include "bank/module_group.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "bank/module_group_run.h"
#include "random_module.h"
#include "util/error.h"

namespace grasptune {
namespace {

using testing::RandomModule;

struct Shape {
  int d, h, k, l;
  bool skip, clamp;
};

Module ShapedModule(const Shape& s, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  Module m = RandomModule(s.d, s.h, s.k, s.l, rng);
  if (s.skip) {
    m.skip.x_mean = Eigen::RowVectorXd::NullaryExpr(s.d, [&] { return 3 + g(rng); });
    m.skip.t_mean = Eigen::RowVectorXd::NullaryExpr(kNumAngles, [&] { return 30 * g(rng); });
    m.skip.w = Eigen::MatrixXd::NullaryExpr(s.d, kNumAngles, [&] { return 2 * g(rng); });
  }
  if (s.clamp) {  // narrow enough that some candidates meet it
    m.pose_min = Eigen::RowVectorXd::Constant(kNumAngles, 0);
    m.pose_max = Eigen::RowVectorXd::Constant(kNumAngles, 60);
  }
  return m;
}

bool SameBits(const float* a, const float* b, size_t n) { return std::memcmp(a, b, n * sizeof(float)) == 0; }

// Every module of a group, evaluated by the group (CPU vectors and portable
// lanes) and one by one by the reference evaluator: the same bytes.
void ExpectGroupMatchesReference(const Shape& shape, int modules, uint64_t seed, int n = 37) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<CompiledModule> compiled;
  for (int j = 0; j < modules; ++j) compiled.emplace_back(ShapedModule(shape, rng));
  std::vector<const CompiledModule*> ptrs;
  for (const auto& c : compiled) ptrs.push_back(&c);
  const ModuleGroup group(ptrs);
  ASSERT_EQ(group.size(), modules);

  // Features around the standardisation, some far out (tanh saturates).
  RowMatrixF x = RowMatrixF::NullaryExpr(n, shape.d, [&] { return float(3 + 2 * g(rng)); });
  if (n > 6) {
    x.row(5).array() *= 40.0f;
    x.row(6).setZero();
  }

  const int stride = modules * kNumAngles + 3;  // row padding that must stay untouched
  RowMatrixF ref_poses = RowMatrixF::Constant(n, stride, -7.0f), ref_err = RowMatrixF::Constant(n, modules, -7.0f);
  ModuleScratch ms;
  for (int j = 0; j < modules; ++j)
    compiled[j].Evaluate(x.data(), n, ref_poses.data() + j * kNumAngles, stride, ref_err.data() + j, modules, ms);

  GroupScratch gs;
  for (bool portable : {false, true}) {
    RowMatrixF poses = RowMatrixF::Constant(n, stride, -7.0f), err = RowMatrixF::Constant(n, modules, -7.0f);
    if (portable)
      group.EvaluateIn<lanes::PortableLanes>(x.data(), n, poses.data(), stride, err.data(), modules, gs);
    else
      group.Evaluate(x.data(), n, poses.data(), stride, err.data(), modules, gs);
    EXPECT_TRUE(SameBits(poses.data(), ref_poses.data(), poses.size())) << "poses, portable=" << portable;
    EXPECT_TRUE(SameBits(err.data(), ref_err.data(), err.size())) << "errors, portable=" << portable;
  }
  // The reference's candidates differ between samples and modules (the
  // comparison above is not of constants), and the clamp acted.
  if (n > 1) {
    EXPECT_GT((ref_poses.row(0) - ref_poses.row(1)).norm(), 1.0f);
  }
  if (modules > 1) {
    EXPECT_GT((ref_poses.row(0).head(16) - ref_poses.row(0).segment(16, 16)).norm(), 1.0f);
  }
  if (shape.skip && shape.clamp) {  // CompiledModule clamps only with a skip path
    const auto p = ref_poses.leftCols(modules * kNumAngles).array();
    EXPECT_GT((p == 0.0f).count() + (p == 60.0f).count(), 0);
  }
}

TEST(ModuleGroup, PaperShapeWithSkipAndClampGivesTheReferenceBytes) {
  for (int modules : {1, 2, 7, 8}) ExpectGroupMatchesReference({30, 9, 10, 9, true, true}, modules, 10 + modules);
}

// Groups of up to four modules put 8 / w samples side by side (w: the size
// rounded up to a power of two); a last pass with fewer samples, and a
// single sample, still give the reference's bytes.
TEST(ModuleGroup, SmallGroupsPackSamplesAndGiveTheReferenceBytes) {
  std::mt19937_64 rng(4);
  std::vector<CompiledModule> compiled;
  for (int j = 0; j < 8; ++j) compiled.emplace_back(ShapedModule({30, 9, 10, 9, true, true}, rng));
  const int want[] = {8, 4, 2, 2, 1, 1, 1, 1};
  for (int size = 1; size <= 8; ++size) {
    std::vector<const CompiledModule*> ptrs;
    for (int j = 0; j < size; ++j) ptrs.push_back(&compiled[j]);
    EXPECT_EQ(ModuleGroup(ptrs).samples_per_pass(), want[size - 1]) << size << " modules";
  }
  for (int modules : {1, 2, 3, 4})
    for (int n : {1, 2, 3, 5, 9}) ExpectGroupMatchesReference({30, 9, 10, 9, true, true}, modules, 40 + n, n);
  ExpectGroupMatchesReference({13, 5, 3, 7, false, false}, 2, 50, 11);
}

TEST(ModuleGroup, OddShapesWithoutSkipGiveTheReferenceBytes) {
  ExpectGroupMatchesReference({13, 5, 3, 7, false, false}, 3, 21);
  ExpectGroupMatchesReference({30, 17, 1, 11, false, true}, 8, 22);
  ExpectGroupMatchesReference({8, 2, 12, 20, true, false}, 5, 23);
}

TEST(ModuleGroup, RejectsMixedShapesAndBadSizes) {
  std::mt19937_64 rng(3);
  const CompiledModule a(ShapedModule({30, 9, 10, 9, true, true}, rng));
  const CompiledModule other_k(ShapedModule({30, 9, 4, 9, true, true}, rng));
  const CompiledModule no_skip(ShapedModule({30, 9, 10, 9, false, true}, rng));
  const CompiledModule no_clamp(ShapedModule({30, 9, 10, 9, true, false}, rng));
  EXPECT_TRUE(ModuleGroup::SameShape(a, a));
  EXPECT_FALSE(ModuleGroup::SameShape(a, other_k));
  EXPECT_FALSE(ModuleGroup::SameShape(a, no_skip));
  EXPECT_FALSE(ModuleGroup::SameShape(a, no_clamp));
  EXPECT_THROW(ModuleGroup({&a, &other_k}), Error);
  EXPECT_THROW(ModuleGroup(std::vector<const CompiledModule*>{}), Error);
  EXPECT_THROW(ModuleGroup(std::vector<const CompiledModule*>(9, &a)), Error);
}

}  // namespace
}  // namespace grasptune
