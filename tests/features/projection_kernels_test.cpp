// Every int16 kernel this CPU runs gives the reference kernel's features bit
// for bit: alone, in any batch, at the overflow bound. Kernels the CPU lacks
// are skipped, by name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "features/projection_kernel.h"
#include "features/projection_kernel_choice.h"
#include "util/error.h"

namespace grasptune {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A random basis with the PCA's shape of magnitudes: one large component,
// the rest smaller, of both signs; quantised at the largest safe scales.
QuantizedBasis RandomBasis(int pixels, int dims, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0, 1);
  RowMatrix b(dims, pixels);
  for (int d = 0; d < dims; ++d)
    for (int i = 0; i < pixels; ++i) b(d, i) = (d == 0 ? 1.0f + 0.1f * g(rng) : g(rng)) / float(d + 1);
  Eigen::VectorXf mean = Eigen::VectorXf::NullaryExpr(pixels, [&] { return 0.5f + 0.1f * g(rng); });
  return QuantizeBasis(b, mean);
}

std::vector<uint8_t> RandomImages(int n, int pixels, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> v(size_t(n) * pixels);
  for (auto& p : v) p = uint8_t(rng() >> 56);
  return v;
}

// Per component the two images at the bound: 255 where its weight is
// positive (negative), 0 elsewhere; then all 0 and all 255.
std::vector<uint8_t> ExtremeImages(const QuantizedBasis& q) {
  std::vector<uint8_t> v;
  for (int d = 0; d < q.dims; ++d)
    for (int sign : {1, -1})
      for (int i = 0; i < q.pixels; ++i) {
        const int16_t w = q.packed[((size_t(d / kProjectionGroup) * q.chunks + i / kProjectionChunk) * kProjectionGroup +
                                    d % kProjectionGroup) * kProjectionChunk + i % kProjectionChunk];
        v.push_back(sign * w > 0 ? 255 : 0);
      }
  v.insert(v.end(), q.pixels, 0);
  v.insert(v.end(), q.pixels, 255);
  return v;
}

std::vector<float> Features(const QuantizedBasis& q, const std::vector<uint8_t>& images, Int16Kernel k) {
  const int n = int(images.size() / q.pixels);
  std::vector<float> x(size_t(n) * q.dims);
  ProjectQuantized(q, images.data(), n, x.data(), k);
  return x;
}

class Int16Kernels : public ::testing::TestWithParam<Int16Kernel> {
 protected:
  void SetUp() override {
    if (!Int16KernelSupported(GetParam())) GTEST_SKIP() << "this CPU lacks the " << Int16KernelName(GetParam()) << " kernel";
  }
};

// Image sizes: the paper's (13,230 pixels, a partial last chunk), a whole
// number of chunks, under one chunk, one chunk and a bit; dims of one
// partial group to five full ones.
TEST_P(Int16Kernels, SameBytesAsReferenceInAnyBatch) {
  for (const auto& [pixels, dims] : {std::pair{98 * 135, 30}, std::pair{64, 12}, std::pair{77, 7}, std::pair{33, 1},
                                      std::pair{500, 13}}) {
    const QuantizedBasis q = RandomBasis(pixels, dims, 21 + pixels);
    const std::vector<uint8_t> images = RandomImages(11, pixels, 5 + dims);
    const std::vector<float> ref = Features(q, images, Int16Kernel::kReference);
    for (int start = 0; start < 11; ++start)
      for (int n = 1; start + n <= 11; ++n) {
        // A copy of just these images: a kernel reading past them would be
        // caught by the sanitizers, and by this test where it changes bytes.
        std::vector<uint8_t> part(images.begin() + size_t(start) * pixels, images.begin() + size_t(start + n) * pixels);
        const std::vector<float> x = Features(q, part, GetParam());
        ASSERT_EQ(0, std::memcmp(x.data(), ref.data() + size_t(start) * dims, x.size() * sizeof(float)))
            << Int16KernelName(GetParam()) << ": images " << start << ".." << start + n - 1 << " of " << pixels
            << " pixels, " << dims << " dims";
      }
  }
}

// From 16 images on, with more than 64 chunks of pixels, the SIMD kernels
// take their blocked path (images in blocks of 32, pixels in blocks of 64
// chunks): whole and partial blocks of both, with and without a partial
// last chunk.
TEST_P(Int16Kernels, SameBytesAsReferenceForManyImages) {
  for (const auto& [pixels, dims] : {std::pair{98 * 135, 30}, std::pair{32 * 130, 7}, std::pair{2049, 13}}) {
    const QuantizedBasis q = RandomBasis(pixels, dims, 60 + pixels);
    for (int n : {15, 16, 37, 70}) {
      const std::vector<uint8_t> images = RandomImages(n, pixels, 7 + n);
      const std::vector<float> ref = Features(q, images, Int16Kernel::kReference);
      const std::vector<float> x = Features(q, images, GetParam());
      ASSERT_EQ(0, std::memcmp(x.data(), ref.data(), x.size() * sizeof(float)))
          << Int16KernelName(GetParam()) << ": " << n << " images of " << pixels << " pixels, " << dims << " dims";
    }
  }
}

TEST_P(Int16Kernels, SameBytesAsReferenceAtTheBound) {
  for (const auto& [pixels, dims] : {std::pair{98 * 135, 12}, std::pair{77, 7}}) {
    const QuantizedBasis q = RandomBasis(pixels, dims, 40 + dims);
    const std::vector<uint8_t> images = ExtremeImages(q);
    const std::vector<float> ref = Features(q, images, Int16Kernel::kReference);
    const std::vector<float> x = Features(q, images, GetParam());
    ASSERT_EQ(0, std::memcmp(x.data(), ref.data(), x.size() * sizeof(float)))
        << Int16KernelName(GetParam()) << ": " << pixels << " pixels";
  }
}

// The reference itself at the bound: the exact centred sum, in double.
TEST(Int16Reference, ExactAtTheBound) {
  const int pixels = 98 * 135, dims = 6;
  const QuantizedBasis q = RandomBasis(pixels, dims, 77);
  const std::vector<uint8_t> images = ExtremeImages(q);
  const std::vector<float> x = Features(q, images, Int16Kernel::kReference);
  const int n = int(images.size() / pixels);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dims; ++d) {
      int64_t exact = 0;
      for (int j = 0; j < pixels; ++j)
        exact += int64_t(q.packed[((size_t(d / kProjectionGroup) * q.chunks + j / kProjectionChunk) * kProjectionGroup +
                                   d % kProjectionGroup) * kProjectionChunk + j % kProjectionChunk]) *
                 (images[size_t(i) * pixels + j] - 128);
      ASSERT_LE(std::llabs(exact), q.bound[d]);
      EXPECT_EQ(x[size_t(i) * dims + d], float(double(exact) * q.dequant[d] - q.offset[d])) << i << " " << d;
    }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, Int16Kernels, ::testing::ValuesIn(kAllInt16Kernels),
                         [](const auto& info) { return std::string(Int16KernelName(info.param)); });

TEST(Int16KernelChoice, NamesRoundTrip) {
  for (Int16Kernel k : kAllInt16Kernels) {
    if (!Int16KernelSupported(k)) continue;
    EXPECT_EQ(SelectInt16Kernel(Int16KernelName(k)), k);
  }
  EXPECT_TRUE(Int16KernelSupported(Int16Kernel::kReference));
}

TEST(Int16KernelChoice, DefaultIsTheFirstSupportedByPreference) {
  const Int16Kernel k = SelectInt16Kernel(nullptr);
  EXPECT_TRUE(Int16KernelSupported(k));
  EXPECT_EQ(SelectInt16Kernel(""), k);
#if defined(__x86_64__)
  // Every x86-64-v3 CPU has AVX2: the portable reference is never the default.
  EXPECT_NE(k, Int16Kernel::kReference);
#endif
}

TEST(Int16KernelChoice, ActiveFollowsTheEnvironment) {
  EXPECT_EQ(ActiveInt16Kernel(), SelectInt16Kernel(std::getenv("GRASPTUNE_KERNEL")));
  EXPECT_STREQ(ProjectionKernelName(), Int16KernelName(ActiveInt16Kernel()));
}

TEST(Int16KernelChoice, UnknownNameIsAnErrorNamingTheChoices) {
  try {
    SelectInt16Kernel("avx9000");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("GRASPTUNE_KERNEL=avx9000"), std::string::npos) << what;
    for (Int16Kernel k : kAllInt16Kernels) EXPECT_NE(what.find(Int16KernelName(k)), std::string::npos) << what;
  }
}

TEST(Int16KernelChoice, KernelTheCpuLacksIsAnError) {
  int lacking = 0;
  for (Int16Kernel k : kAllInt16Kernels) {
    if (Int16KernelSupported(k)) continue;
    ++lacking;
    try {
      SelectInt16Kernel(Int16KernelName(k));
      ADD_FAILURE() << "no error for " << Int16KernelName(k);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("GRASPTUNE_KERNEL=") + Int16KernelName(k)), std::string::npos) << what;
      EXPECT_NE(what.find("lacks"), std::string::npos) << what;
      EXPECT_NE(what.find("reference"), std::string::npos) << what;
    }
  }
  if (lacking == 0) GTEST_SKIP() << "this CPU runs every kernel";
}

}  // namespace
}  // namespace grasptune
