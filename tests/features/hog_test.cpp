// HOG descriptor: known answers on edges, block normalisation, contrast
// invariance, bad options; HOG-PCA: round trip and thread independence; the
// extractor registry.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "features/hog.h"
#include "features/hog_pca.h"
#include "synthetic_images.h"
#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

// A 16 x 16 image, one 16x16-pixel cell, one block: the descriptor is the
// cell's histogram, L2-Hys normalised.
std::vector<float> OneCell(const std::vector<float>& img, int bins = 9) {
  HogOptions o;
  o.bins = bins;
  o.cell = 16;
  o.block = 1;
  HogDescriptor h(16, 16, o);
  EXPECT_EQ(h.dim(), bins);
  std::vector<float> d(h.dim());
  h.Compute(img.data(), d.data());
  return d;
}

TEST(Hog, AVerticalEdgeVotesIntoTheZeroDegreeBins) {
  std::vector<float> img(256);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) img[y * 16 + x] = x >= 8 ? 1.0f : 0.0f;
  std::vector<float> d = OneCell(img);
  // Gradient along +x: orientation 0, halfway between the centres of bin 0
  // (10 deg) and bin 8 (170 deg, wrapping round).
  EXPECT_NEAR(d[0], d[8], 1e-6);
  EXPECT_GT(d[0], 0.5f);
  for (int b = 1; b < 8; ++b) EXPECT_EQ(d[b], 0.0f) << b;
}

TEST(Hog, AHorizontalEdgeVotesIntoTheNinetyDegreeBin) {
  std::vector<float> img(256);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) img[y * 16 + x] = y >= 5 ? 0.8f : 0.1f;
  std::vector<float> d = OneCell(img);
  for (int b = 0; b < 9; ++b) EXPECT_NEAR(d[b], b == 4 ? 1.0f : 0.0f, 1e-6) << b;
}

TEST(Hog, BlocksAreUnitVectorsAndContrastDoesNotMatter) {
  RowMatrixXf img = testing::LowRankImages(1, 135 * 98, 3, 0.05, 4);
  HogDescriptor h(135, 98);
  ASSERT_EQ(h.cells_x(), 12);
  ASSERT_EQ(h.cells_y(), 16);
  ASSERT_EQ(h.dim(), 15 * 11 * 4 * 9);
  std::vector<float> a(h.dim()), b(h.dim());
  h.Compute(img.data(), a.data());
  RowMatrixXf dim = 0.5f * img;
  h.Compute(dim.data(), b.data());
  for (int blk = 0; blk < 15 * 11; ++blk) {
    double norm = 0;
    for (int k = 0; k < 36; ++k) norm += double(a[blk * 36 + k]) * a[blk * 36 + k];
    EXPECT_NEAR(norm, 1.0, 1e-4) << blk;
  }
  for (int i = 0; i < h.dim(); ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << i;
}

TEST(Hog, OptionsThatDoNotFitAreErrors) {
  HogOptions o;
  o.cell = 80;  // 98 px wide: one cell across, no 2x2 block
  EXPECT_THROW(HogDescriptor(135, 98, o), Error);
  o = {};
  o.bins = 1;
  EXPECT_THROW(HogDescriptor(135, 98, o), Error);
}

TEST(HogPca, RoundTripAndThreadCountGiveTheSameBytes) {
  const int h = 40, w = 32;
  RowMatrixXf imgs = testing::LowRankImages(60, h * w, 5, 0.02, 8);
  HogPca fe(h, w, 6);
  std::mt19937_64 rng(3);
  fe.Fit(imgs, rng);
  const RowMatrixXf f2 = fe.Transform(imgs);
  const RowMatrixXf f1 = [&] {
    const test_support::ScopedThreadCount one(1);
    return fe.Transform(imgs);
  }();
  EXPECT_TRUE(f1 == f2);
  ArchiveWriter out("features");
  SaveFeatureExtractor(fe, out);
  const std::string bytes = out.Bytes();
  ArchiveReader in(bytes, "features", "mem");
  std::unique_ptr<FeatureExtractor> back = LoadFeatureExtractor(in);
  ASSERT_EQ(back->name(), "hog-pca");
  EXPECT_EQ(back->input_dim(), h * w);
  EXPECT_TRUE(back->Transform(imgs) == f2);
  EXPECT_THROW(fe.Transform(RowMatrixXf::Zero(2, h * w + 1)), Error);
}

TEST(FeatureRegistry, MakesEveryRegisteredExtractorAndRejectsUnknownNames) {
  for (const auto& [name, description] : FeatureExtractorNames()) {
    FeatureSpec spec{name, 4, 40, 32};
    EXPECT_EQ(MakeFeatureExtractor(spec)->name(), name);
    EXPECT_FALSE(description.empty());
  }
  EXPECT_THROW(MakeFeatureExtractor({"sift", 4, 40, 32}), Error);
  EXPECT_THROW(MakeFeatureExtractor({"pca", 0, 40, 32}), Error);
}

}  // namespace
}  // namespace grasptune
