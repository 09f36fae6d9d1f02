#include "bank/image_projector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "features/pca.h"

namespace grasptune {
namespace {

// Smooth blobs on a noisy background, so the PCA basis has the large, mostly
// positive leading component and the fine structure of real hand images.
std::vector<uint8_t> BlobImages(int n, int w, int h, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<uint8_t> v(size_t(n) * w * h);
  for (int i = 0; i < n; ++i) {
    const double cx = w * (0.3 + 0.4 * u(rng)), cy = h * (0.3 + 0.4 * u(rng)), r = 0.15 * w + 0.2 * w * u(rng);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (r * r);
        const double g = 40 + 180 * std::exp(-d2) + 25 * u(rng);
        v[(size_t(i) * h + y) * w + x] = uint8_t(std::clamp(std::lround(g), 0L, 255L));
      }
  }
  return v;
}

std::unique_ptr<Pca> FitPca(const std::vector<uint8_t>& images, int pixels, int dims, uint64_t seed) {
  RowMatrixXf f(images.size() / pixels, pixels);
  for (size_t i = 0; i < images.size(); ++i) f.data()[i] = images[i] / 255.0f;
  auto pca = std::make_unique<Pca>(dims);
  std::mt19937_64 rng(seed);
  pca->Fit(f, rng);
  return pca;
}

RowMatrixF Project(const ImageProjector& p, const std::vector<uint8_t>& images, int n) {
  RowMatrixF x(n, p.dims());
  std::vector<float> scratch;
  p.Project(images.data(), n, x.data(), scratch);
  return x;
}

// Double-precision reference x = B (p / 255 - m).
Eigen::MatrixXd Reference(const Pca& pca, const std::vector<uint8_t>& images, int n) {
  const int pixels = pca.input_dim();
  Eigen::MatrixXd x(n, pca.output_dim());
  const Eigen::MatrixXd b = pca.basis().cast<double>();
  const Eigen::VectorXd m = pca.mean().cast<double>();
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd p(pixels);
    for (int j = 0; j < pixels; ++j) p[j] = images[size_t(i) * pixels + j] / 255.0;
    x.row(i) = (b * (p - m)).transpose();
  }
  return x;
}

// With this process's kernel (the best the CPU has, or GRASPTUNE_KERNEL's):
// they run on every CPU. projection_kernels_test.cpp compares the kernels.
class IntegerProjection : public ::testing::Test {};

// The paper's image size (13,230 pixels, not a multiple of 32: the masked
// tail is exercised) and D = 30 (five register groups).
TEST_F(IntegerProjection, AgreesWithFloatAndDoubleWithinBound) {
  constexpr int kW = 98, kH = 135, kP = kW * kH, kD = 30, kN = 40;
  std::mt19937_64 rng(11);
  std::vector<uint8_t> fit = BlobImages(48, kW, kH, rng);
  auto pca = FitPca(fit, kP, kD, 3);
  std::vector<uint8_t> test = BlobImages(kN, kW, kH, rng);
  ImageProjector integer(*pca, ProjectionKernel::kInteger), fl(*pca, ProjectionKernel::kFloat);
  ASSERT_EQ(integer.kernel(), ProjectionKernel::kInteger);
  ASSERT_EQ(fl.kernel(), ProjectionKernel::kFloat);
  const RowMatrixF xi = Project(integer, test, kN), xf = Project(fl, test, kN);
  const Eigen::MatrixXd xr = Reference(*pca, test, kN);
  double worst = 0;
  for (int i = 0; i < kN; ++i) {
    const double norm = xr.row(i).norm();
    ASSERT_GT(norm, 1.0);
    const double ei = (xi.row(i).cast<double>() - xr.row(i)).norm() / norm;
    const double ef = (xf.row(i).cast<double>() - xr.row(i)).norm() / norm;
    worst = std::max(worst, ei);
    EXPECT_LT(ei, 1e-4) << "image " << i;
    EXPECT_LT(ef, 1e-4) << "image " << i;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  // Quantisation is visible (the kernel really is integer) but small.
  EXPECT_GT(worst, 1e-9);
}

// Each scale is the largest safe one: the overflow bound holds, and a 1%
// larger scale would break it or the int16 range.
TEST_F(IntegerProjection, ScalesAreLargestSafe) {
  constexpr int kW = 98, kH = 135, kP = kW * kH;
  std::mt19937_64 rng(12);
  auto pca = FitPca(BlobImages(32, kW, kH, rng), kP, 12, 4);
  const QuantizedBasis q = QuantizeBasis(pca->basis(), pca->mean());
  ASSERT_EQ(q.groups, 2);
  ASSERT_EQ(q.chunks, (kP + 31) / 32);
  for (int d = 0; d < q.dims; ++d) {
    EXPECT_LE(q.bound[d], std::numeric_limits<int32_t>::max());
    int max_q = 0;
    for (int i = 0; i < kP; ++i) max_q = std::max(max_q, std::abs(int(q.packed[((size_t(d / 6) * q.chunks + i / 32) * 6 + d % 6) * 32 + i % 32])));
    const bool near_overflow = q.bound[d] * 1.01 > double(std::numeric_limits<int32_t>::max());
    const bool near_range = max_q * 1.01 > 32767;
    EXPECT_TRUE(near_overflow || near_range) << "component " << d << " bound " << q.bound[d] << " max " << max_q;
  }
}

// The worst image for a component (255 where its weight is positive, 0
// elsewhere) reaches the bound; the result must not wrap around.
TEST_F(IntegerProjection, WorstCaseImageDoesNotOverflow) {
  constexpr int kW = 98, kH = 135, kP = kW * kH;
  std::mt19937_64 rng(13);
  auto pca = FitPca(BlobImages(32, kW, kH, rng), kP, 6, 5);
  std::vector<uint8_t> worst(2 * kP);
  for (int i = 0; i < kP; ++i) {
    worst[i] = pca->basis()(0, i) > 0 ? 255 : 0;
    worst[kP + i] = pca->basis()(0, i) < 0 ? 255 : 0;
  }
  ImageProjector integer(*pca, ProjectionKernel::kInteger);
  const RowMatrixF x = Project(integer, worst, 2);
  const Eigen::MatrixXd r = Reference(*pca, worst, 2);
  for (int i = 0; i < 2; ++i)
    for (int d = 0; d < 6; ++d) EXPECT_NEAR(x(i, d), r(i, d), 1e-4 * r.row(i).norm()) << i << " " << d;
}

// Exact integer sums: every blocking of the batch (4-image blocks and the 1-,
// 2-, 3-image remainders) gives each image the same bytes; also for a small
// image whose pixel count (77) is under one chunk plus a tail, and D = 7.
TEST_F(IntegerProjection, SameBytesAloneAndInAnyBatch) {
  for (const auto& [w, h, d] : {std::tuple{98, 135, 30}, std::tuple{7, 11, 7}}) {
    const int p = w * h;
    std::mt19937_64 rng(14);
    auto pca = FitPca(BlobImages(40, w, h, rng), p, d, 6);
    std::vector<uint8_t> images = BlobImages(11, w, h, rng);
    ImageProjector integer(*pca, ProjectionKernel::kInteger);
    const RowMatrixF all = Project(integer, images, 11);
    for (int start = 0; start < 11; ++start)
      for (int n = 1; start + n <= 11; n += 2) {
        std::vector<uint8_t> part(images.begin() + size_t(start) * p, images.begin() + size_t(start + n) * p);
        const RowMatrixF x = Project(integer, part, n);
        for (int i = 0; i < n; ++i)
          ASSERT_EQ(0, std::memcmp(x.row(i).data(), all.row(start + i).data(), sizeof(float) * d))
              << "image " << start + i << " in a batch of " << n << " (" << w << "x" << h << ")";
      }
  }
}

// The float fallback, too, gives an image the same bytes alone and batched.
TEST(FloatProjection, SameBytesAloneAndInABatch) {
  constexpr int kW = 98, kH = 135, kP = kW * kH;
  std::mt19937_64 rng(15);
  auto pca = FitPca(BlobImages(40, kW, kH, rng), kP, 30, 7);
  std::vector<uint8_t> images = BlobImages(9, kW, kH, rng);
  ImageProjector fl(*pca, ProjectionKernel::kFloat);
  const RowMatrixF all = Project(fl, images, 9);
  for (int i = 0; i < 9; ++i) {
    std::vector<uint8_t> one(images.begin() + size_t(i) * kP, images.begin() + size_t(i + 1) * kP);
    const RowMatrixF x = Project(fl, one, 1);
    ASSERT_EQ(0, std::memcmp(x.data(), all.row(i).data(), sizeof(float) * 30)) << "image " << i;
  }
}

}  // namespace
}  // namespace grasptune
