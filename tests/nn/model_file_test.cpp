// Crafted model files: sizes chosen so that the parameter count overflows a
// 32-bit int (1e6 x 1e6 layers). Loading must give a clear Error before
// anything of that size is allocated.
#include <gtest/gtest.h>

#include "nn/mdn.h"
#include "nn/mlp.h"
#include "nn/mlp_core.h"
#include "util/archive.h"
#include "util/error.h"

namespace grasptune {
namespace {

void AddStandardizer(ArchiveWriter& w, const std::string& prefix, int cols) {
  w.MatrixD(prefix + ".mean", Eigen::MatrixXd::Zero(1, cols));
  w.MatrixD(prefix + ".scale", Eigen::MatrixXd::Ones(1, cols));
}

std::string CraftedMlp(const std::vector<double>& sizes, int weights) {
  ArchiveWriter c("mlp");
  c.VectorD("sizes", Eigen::Map<const Eigen::VectorXd>(sizes.data(), Eigen::Index(sizes.size())));
  c.VectorD("weights", Eigen::VectorXd::Zero(weights));
  AddStandardizer(c, "input", 1);
  AddStandardizer(c, "target", 1);
  ArchiveWriter w("test");
  w.Child("mlp", c);
  return w.Bytes();
}

std::string CraftedMdn(int64_t inputs, int64_t hidden, int64_t kernels, int64_t outputs, int weights) {
  ArchiveWriter c("mdn");
  c.I64("inputs", inputs);
  c.I64("hidden", hidden);
  c.I64("kernels", kernels);
  c.I64("outputs", outputs);
  c.F64("sigma_floor", 1e-3);
  c.VectorD("weights", Eigen::VectorXd::Zero(weights));
  AddStandardizer(c, "input", 1);
  AddStandardizer(c, "target", 1);
  ArchiveWriter w("test");
  w.Child("mdn", c);
  return w.Bytes();
}

TEST(ModelFile, MlpSizesThatOverflowAnIntAreErrors) {
  // 1e6 -> 1e6 -> 1e6: 2e12 parameters (an int count wraps negative).
  const std::string bytes = CraftedMlp({1e6, 1e6, 1e6}, 3);
  ArchiveReader r(bytes, "test", "mem");
  try {
    Mlp::Load(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("parameters"), std::string::npos) << e.what();
  }
  // Sizes that fit an int but disagree with the stored weights: an Error
  // (and no allocation of the claimed 1e8 weights).
  const std::string big = CraftedMlp({1e4, 1e4, 1}, 3);
  ArchiveReader rb(big, "test", "mem");
  EXPECT_THROW(Mlp::Load(rb), Error);
  // The honest file of the same form loads.
  const std::string ok = CraftedMlp({1, 2, 1}, 7);
  ArchiveReader ro(ok, "test", "mem");
  EXPECT_EQ(Mlp::Load(ro).num_parameters(), 7);
}

TEST(ModelFile, MdnSizesThatOverflowAnIntAreErrors) {
  // Every size at its 1e6 limit: kernels * (2 + outputs) alone is 1e12.
  const std::string bytes = CraftedMdn(1000000, 1000000, 1000000, 1000000, 3);
  ArchiveReader r(bytes, "test", "mem");
  try {
    Mdn::Load(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("invalid MDN sizes"), std::string::npos) << e.what();
  }
  // Output rows fit, the total does not.
  const std::string total = CraftedMdn(30, 1000000, 1000000, 16, 3);
  ArchiveReader rt(total, "test", "mem");
  EXPECT_THROW(Mdn::Load(rt), Error);
  // 1 -> 2 -> 1 kernel of 1 output (3 rows): 2*2 + 3*3 = 13 weights.
  const std::string ok = CraftedMdn(1, 2, 1, 1, 13);
  ArchiveReader ro(ok, "test", "mem");
  EXPECT_EQ(Mdn::Load(ro).num_parameters(), 13);
}

TEST(ModelFile, ParameterCountIsCheckedIn64Bits) {
  EXPECT_EQ(MlpParameterCount({16, 9, 30}), 9 * 17 + 30 * 10);
  EXPECT_THROW(MlpParameterCount({100000, 100000, 100000}), Error);
  EXPECT_THROW(MlpParameterCount({46341, 46341}), Error);  // 46341 * 46342 > 2^31 - 1
  EXPECT_THROW(MlpParameterCount({3, 0, 2}), Error);
  EXPECT_THROW(Mdn(1000000, 1000000, 1000000, 1000000), Error);
  EXPECT_THROW(Mlp({1000000, 1000000, 1000000}), Error);
}

}  // namespace
}  // namespace grasptune
