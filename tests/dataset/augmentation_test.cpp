// Augmented data sets (GenerateOptions::augment): the options travel in the
// file, the same seed gives the same bytes on any thread count, the actions
// are the plain set's, and the draws stay within their bounds.
#include "dataset/augmentation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dataset/generator.h"
#include "util/error.h"
#include "util/json_text.h"
#include "../common/small_dataset.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

GenerateOptions AugmentedSmall(const AugmentOptions& augment, int threads = 1, uint64_t seed = 5) {
  GenerateOptions o = test_support::SmallDatasetOptions({-40, 40}, 3, 4, seed);
  o.render.width = 49;  // large enough to measure a shift of a few pixels
  o.render.height = 68;
  o.augment = augment;
  o.threads = threads;
  return o;
}

AugmentOptions ShiftOnly(double px) {
  AugmentOptions a;
  a.shift_px = px;
  return a;
}

struct AugmentedCentreXY {
  double x = 0, y = 0;
};

// Centroid of the pixels more than 20 levels above the frame's corner.
AugmentedCentreXY AugmentedCentre(const Dataset& d, size_t i) {
  const uint8_t* img = d.image(i);
  const int bg = img[0];
  double n = 0, sx = 0, sy = 0;
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x)
      if (img[size_t(y) * d.width + x] > bg + 20) n += 1, sx += x, sy += y;
  EXPECT_GT(n, 10) << "frame " << i;
  return {sx / n, sy / n};
}

TEST(Augmentation, OptionsRoundTripThroughTheFile) {
  const AugmentOptions a = AugmentOptions::Default();
  const Dataset d = GenerateDataset(AugmentedSmall(a));
  const std::filesystem::path path = test_support::TestTempDir() / "augmented.h5";
  WriteDataset(path, d);
  const Dataset back = ReadDataset(path);
  const nlohmann::json j = ParseJson(back.generator_options_json);
  ASSERT_TRUE(j.contains("augment"));
  const AugmentOptions r = AugmentOptions::FromJson(j["augment"], path.string());
  EXPECT_EQ(r.shift_px, a.shift_px);
  EXPECT_EQ(r.distance, a.distance);
  EXPECT_EQ(r.roll_deg, a.roll_deg);
  EXPECT_EQ(r.ambient, a.ambient);
  EXPECT_EQ(r.gain, a.gain);
  EXPECT_EQ(r.background_max, a.background_max);
  EXPECT_EQ(back.images, d.images);
  // A plain set has no record: its options (and cache key) are what they were.
  EXPECT_FALSE(ParseJson(GenerateDataset(AugmentedSmall({})).generator_options_json).contains("augment"));
  EXPECT_NE(AugmentedSmall(a).ToJson(), AugmentedSmall({}).ToJson());
  EXPECT_NE(AugmentedSmall(ShiftOnly(3)).ToJson(), AugmentedSmall(ShiftOnly(4)).ToJson());
}

TEST(Augmentation, SameSeedSameBytesWhateverTheThreads) {
  const Dataset one = GenerateDataset(AugmentedSmall(AugmentOptions::Default(), 1));
  const Dataset two = GenerateDataset(AugmentedSmall(AugmentOptions::Default(), 2));
  EXPECT_EQ(one.images, two.images);
  EXPECT_EQ(one.joints, two.joints);
  const Dataset other_seed = GenerateDataset(AugmentedSmall(AugmentOptions::Default(), 2, 6));
  EXPECT_NE(one.images, other_seed.images);
  // The actions are the plain set's: same angles, other pictures.
  const Dataset plain = GenerateDataset(AugmentedSmall({}, 2));
  EXPECT_EQ(one.joints, plain.joints);
  EXPECT_EQ(one.view_azimuth_deg, plain.view_azimuth_deg);
  EXPECT_NE(one.images, plain.images);
}

TEST(Augmentation, ShiftMovesTheHandWithinItsBound) {
  const double bound = 4;
  const Dataset plain = GenerateDataset(AugmentedSmall({}));
  const Dataset moved = GenerateDataset(AugmentedSmall(ShiftOnly(bound)));
  double largest = 0;
  for (size_t i = 0; i < plain.size(); ++i) {
    const AugmentedCentreXY p = AugmentedCentre(plain, i), m = AugmentedCentre(moved, i);
    // Thresholding a shifted anti-aliased silhouette moves its centroid by
    // the shift up to a fraction of a pixel.
    EXPECT_LE(std::abs(m.x - p.x), bound + 0.5) << "frame " << i;
    EXPECT_LE(std::abs(m.y - p.y), bound + 0.5) << "frame " << i;
    largest = std::max({largest, std::abs(m.x - p.x), std::abs(m.y - p.y)});
  }
  EXPECT_GT(largest, 1.5);  // 24 draws of U(-4, 4): one beyond 1.5 all but surely
  // One camera per action and view: its frames move alike.
  const size_t frames = 4;
  for (size_t start = 0; start < plain.size(); start += frames) {
    const AugmentedCentreXY p0 = AugmentedCentre(plain, start), m0 = AugmentedCentre(moved, start);
    const AugmentedCentreXY p1 = AugmentedCentre(plain, start + frames - 1), m1 = AugmentedCentre(moved, start + frames - 1);
    EXPECT_NEAR(m0.x - p0.x, m1.x - p1.x, 0.6) << "frames from " << start;
    EXPECT_NEAR(m0.y - p0.y, m1.y - p1.y, 0.6) << "frames from " << start;
  }
}

TEST(Augmentation, BackgroundLevelsDrawnWithinTheirBound) {
  AugmentOptions a;
  a.background_max = 30;
  const Dataset d = GenerateDataset(AugmentedSmall(a));
  int lowest = 255, highest = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    const int corner = d.image(i)[0];
    lowest = std::min(lowest, corner);
    highest = std::max(highest, corner);
  }
  EXPECT_GE(lowest, 0);
  EXPECT_LE(highest, 30);
  EXPECT_GT(highest, lowest);
}

TEST(Augmentation, VariationsStayWithinTheirBounds) {
  const AugmentOptions a = AugmentOptions::Default();
  double far = 1, roll = 0;
  for (int k = 0; k < 50; ++k)
    for (const RenderVariation& v : ActionVariations(a, 0.15, uint64_t(1000 + k), 9)) {
      EXPECT_LE(std::abs(v.shift_x_px), a.shift_px);
      EXPECT_LE(std::abs(v.shift_y_px), a.shift_px);
      EXPECT_LE(std::abs(v.distance_scale - 1), a.distance);
      EXPECT_LE(std::abs(v.roll_deg), a.roll_deg);
      EXPECT_LE(std::abs(v.ambient - 0.15), a.ambient + 1e-12);
      EXPECT_LE(std::abs(v.gain - 1), a.gain);
      EXPECT_GE(v.background, 0);
      EXPECT_LE(v.background, a.background_max);
      far = std::max(far, v.distance_scale);
      roll = std::max(roll, std::abs(v.roll_deg));
      EXPECT_TRUE(v.IsValid(nullptr));
    }
  EXPECT_GT(far, 1.05);  // 450 draws reach near the bounds
  EXPECT_GT(roll, 6);
  for (const RenderVariation& v : ActionVariations({}, 0.15, 7, 9)) EXPECT_TRUE(v.IsPlain());
}

TEST(Augmentation, BadValuesAreRefusedWithTheirName) {
  auto why = [](AugmentOptions a) {
    const GenerateOptions o = AugmentedSmall(a);
    std::string e;
    EXPECT_FALSE(o.IsValid(&e));
    EXPECT_THROW(GenerateDataset(o), Error);
    return e;
  };
  AugmentOptions a;
  a.shift_px = -1;
  EXPECT_NE(why(a).find("augment shift -1 px"), std::string::npos);
  a = {};
  a.shift_px = NAN;
  EXPECT_NE(why(a).find("augment shift"), std::string::npos);
  a = {};
  a.distance = 0.5;
  EXPECT_NE(why(a).find("augment distance 0.5"), std::string::npos);
  a = {};
  a.roll_deg = 40;
  EXPECT_NE(why(a).find("augment roll 40"), std::string::npos);
  a = {};
  a.ambient = 0.2;  // the render's 0.15 - 0.2 < 0
  EXPECT_NE(why(a).find("augment ambient 0.2"), std::string::npos);
  a = {};
  a.gain = 0.6;
  EXPECT_NE(why(a).find("augment gain 0.6"), std::string::npos);
  a = {};
  a.background_max = 101;
  EXPECT_NE(why(a).find("augment background 101"), std::string::npos);
  EXPECT_THROW(AugmentOptions::FromJson(nlohmann::json::array(), "f.h5"), Error);
  EXPECT_THROW(AugmentOptions::FromJson({{"shift_px", "many"}}, "f.h5"), Error);
  EXPECT_THROW(AugmentOptions::FromJson({{"background_max", 2.5}}, "f.h5"), Error);
}

}  // namespace
}  // namespace grasptune
