// The augmented-frame cache shared by the experiments of a run: its frames
// are AugmentFrame's and their measures MeasureFrame's; features prepared
// through it are those prepared without it, bit for bit, for a second bank
// on other classes and views too, which reuses the frames it shares with the
// first; another seed is another entry; Release forgets a data set's frames.
#include "experiments/augmented_frames.h"

#include <gtest/gtest.h>

#include "dataset/generator.h"
#include "experiments/bank_builder.h"
#include "experiments/presets.h"

namespace grasptune {
namespace augmented_frames_test {

const Dataset& SmallSet() {
  static const Dataset data = [] {
    GenerateOptions o;
    o.classes = {"PG", "WH"};
    o.azimuths_deg = {0, 40};
    o.actions = 5;
    o.action.frames = 6;
    o.render.width = 24;
    o.render.height = 33;
    o.render.supersample = 1;
    o.seed = 9;
    o.threads = 2;
    return GenerateDataset(o);
  }();
  return data;
}

BankSpec Spec(std::vector<std::string> classes, std::vector<double> views) {
  BankSpec spec;
  spec.classes = std::move(classes);
  spec.views = std::move(views);
  spec.split = SplitOptions{2, 1, 2};
  spec.components = 5;
  spec.seed = 3;
  spec.train = BankPreset("best");  // normalised and augmented
  spec.train.threads = 2;
  return spec;
}

void ExpectSameFeatures(const PreparedFeatures& a, const PreparedFeatures& b) {
  ASSERT_EQ(a.modules.size(), b.modules.size());
  EXPECT_EQ(a.normalizer.ToJson(), b.normalizer.ToJson());
  for (size_t m = 0; m < a.modules.size(); ++m) {
    EXPECT_EQ(a.modules[m].x_train, b.modules[m].x_train) << "module " << m;
    EXPECT_EQ(a.modules[m].x_val, b.modules[m].x_val) << "module " << m;
    EXPECT_EQ(a.train_rows[m], b.train_rows[m]);
  }
}

TEST(AugmentedFrameCache, FeaturesEqualThoseWithoutItAndSharedFramesAreReused) {
  const Dataset& data = SmallSet();
  AugmentedFrameCache cache;
  const BankSpec both = Spec({"PG", "WH"}, {0}), pg = Spec({"PG"}, {0, 40});
  ExpectSameFeatures(PrepareFeatures(data, "small", both, &cache), PrepareFeatures(data, "small", both));
  const size_t after_first = cache.size();
  EXPECT_GT(after_first, 0u);
  ExpectSameFeatures(PrepareFeatures(data, "small", pg, &cache), PrepareFeatures(data, "small", pg));
  // The second bank's PG frames at view 0 were the first's: only view 40 is new.
  const size_t pg_frames = PrepareFeatures(data, "small", pg).modules.size();
  EXPECT_EQ(pg_frames, 2u);
  EXPECT_LT(cache.size(), 2 * after_first);
  EXPECT_GT(cache.size(), after_first);
  // Asking again computes nothing.
  const size_t held = cache.size();
  PrepareFeatures(data, "small", pg, &cache);
  EXPECT_EQ(cache.size(), held);
}

TEST(AugmentedFrameCache, FramesAreAugmentFramesAndTheirMeasures) {
  const Dataset& data = SmallSet();
  const BankTrainOptions best = BankPreset("best");
  AugmentedFrameCache cache;
  const std::vector<size_t> rows{0, 5, 17, 40};
  const auto got = cache.Get(data, best.augmentation, 21, best.normalization, rows, 2);
  ASSERT_EQ(got.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<uint8_t> expect(data.pixels_per_image());
    AugmentFrame(best.augmentation, 21, rows[i], data.image(rows[i]), expect.data(), data.width, data.height);
    EXPECT_EQ(got[i]->pixels, expect) << "row " << rows[i];
    const FrameMeasure m = MeasureFrame(expect.data(), data.width, data.height, best.normalization, "frame");
    EXPECT_EQ(got[i]->measure.hist, m.hist);
    EXPECT_EQ(got[i]->measure.framing.ToJson(), m.framing.ToJson());
  }
  // Another seed is another frame set; the same seed is reused.
  cache.Get(data, best.augmentation, 22, best.normalization, rows, 1);
  EXPECT_EQ(cache.size(), 2 * rows.size());
  const auto again = cache.Get(data, best.augmentation, 21, best.normalization, {5}, 1);
  EXPECT_EQ(again.front(), got[1]);
  EXPECT_EQ(cache.size(), 2 * rows.size());
  // Released: every seed of that data set goes, another data set's stays.
  Dataset other = data;
  cache.Get(other, best.augmentation, 21, best.normalization, {1}, 1);
  cache.Release(data);
  EXPECT_EQ(cache.size(), 1u);
}

}  // namespace augmented_frames_test
}  // namespace grasptune
