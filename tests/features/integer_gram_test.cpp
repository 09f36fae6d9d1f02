#include "features/integer_gram.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "features/projection_kernel_choice.h"

namespace grasptune {
namespace {

std::vector<uint8_t> RandomBytes(int n, int pixels, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> v(size_t(n) * pixels);
  // Not uniform: a bright background with darker structure, as renders are.
  for (auto& b : v) b = uint8_t(rng() % 4 == 0 ? rng() % 256 : 200 + rng() % 56);
  return v;
}

RowMatrixXf Levels(const std::vector<uint8_t>& bytes, int n, int pixels, bool divide) {
  RowMatrixXf x(n, pixels);
  for (size_t e = 0; e < bytes.size(); ++e)
    x.data()[e] = divide ? float(bytes[e]) / 255.0f : float(bytes[e]) * (1.0f / 255.0f);
  return x;
}

TEST(IntegerGram, EightBitLevelsFindsTheBytesEitherWayTheyWereScaled) {
  const int n = 70, pixels = 333;
  const std::vector<uint8_t> bytes = RandomBytes(n, pixels, 1);
  for (bool divide : {false, true}) {
    std::vector<uint8_t> back;
    for (int threads : {1, 2, 3}) {
      ASSERT_TRUE(EightBitLevels(Levels(bytes, n, pixels, divide), &back, threads));
      EXPECT_EQ(back, bytes);
    }
  }
  // One pixel off the levels, out of range or at the ends of the range.
  const RowMatrixXf x = Levels(bytes, n, pixels, false);
  std::vector<uint8_t> back;
  for (float v : {0.5f + 1e-3f, -1.0f / 255.0f, 256.0f / 255.0f, 1.0f + 1e-6f, -0.0f, 0.0f, 1.0f}) {
    RowMatrixXf y = x;
    y(n - 1, pixels - 1) = v;
    const bool level = v == 0.0f || v == 1.0f;
    EXPECT_EQ(EightBitLevels(y, &back, 2), level) << v;
  }
}

// The centred Gram matrix of pixels byte / 255 in long double, directly.
Eigen::MatrixXd BruteForceGram(const std::vector<uint8_t>& bytes, int n, int pixels, const Eigen::VectorXf& mean) {
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      long double s = 0;
      for (int q = 0; q < pixels; ++q)
        s += (bytes[size_t(i) * pixels + q] / 255.0L - mean[q]) * (bytes[size_t(j) * pixels + q] / 255.0L - mean[q]);
      g(i, j) = double(s);
    }
  return g;
}

TEST(IntegerGram, CentredGramIsExactAndTheSameBytesForEveryKernelAndThreadCount) {
  // Sizes that cut the images into several blocks of 30 with a partial last
  // one, and pixels with a partial last chunk of 32.
  const int n = 67, pixels = 1001;
  const std::vector<uint8_t> bytes = RandomBytes(n, pixels, 2);
  const Eigen::VectorXf mean = ColumnMeansOfBytes(bytes.data(), n, pixels, 1);
  for (int q = 0; q < pixels; ++q) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += bytes[size_t(i) * pixels + q];
    ASSERT_EQ(mean[q], float(sum / (255.0 * n))) << q;
  }
  const Eigen::MatrixXd ref = BruteForceGram(bytes, n, pixels, mean);
  const Eigen::MatrixXd g = CentredGramOfBytes(bytes.data(), n, pixels, mean, 1, Int16Kernel::kReference);
  EXPECT_EQ(g, g.transpose());
  EXPECT_LT((g - ref).lpNorm<Eigen::Infinity>(), 1e-11 * ref.lpNorm<Eigen::Infinity>());
  int kernels = 0;
  for (Int16Kernel k : kAllInt16Kernels) {
    if (!Int16KernelSupported(k)) continue;
    ++kernels;
    for (int threads : {1, 2, 3})
      EXPECT_EQ(CentredGramOfBytes(bytes.data(), n, pixels, mean, threads, k), g)
          << Int16KernelName(k) << ", " << threads << " threads";
  }
  EXPECT_GE(kernels, 2);  // the reference and at least one vector kernel compared
}

TEST(IntegerGram, LargestProductsDoNotOverflow) {
  // Every pixel 255 at the largest size: sum = 255^2 * pixels < 2^31.
  const int n = 3, pixels = kMaxGramPixels;
  const std::vector<uint8_t> bytes(size_t(n) * pixels, 255);
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(pixels);
  const Eigen::MatrixXd g = CentredGramOfBytes(bytes.data(), n, pixels, zero, 2, ActiveInt16Kernel());
  EXPECT_EQ(g, Eigen::MatrixXd::Constant(n, n, double(pixels)));
}

}  // namespace
}  // namespace grasptune
