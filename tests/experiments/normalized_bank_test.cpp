// A bank trained with image normalisation (preset best) on a small generated
// set: the normalisation is saved with it and applied by Estimate exactly as
// a caller that normalises first (the command line); a frame without a hand
// is an error naming it; presets paper and no-frame-normalisation train on
// raw frames; older model files (format 3) load without normalisation; D is
// the preset's, capped on a small set.
#include <gtest/gtest.h>

#include <filesystem>

#include "bank/module_bank.h"
#include "dataset/generator.h"
#include "experiments/bank_builder.h"
#include "experiments/presets.h"
#include "test_paths.h"
#include "util/error.h"

namespace grasptune {
namespace {

struct Fixture {
  Dataset data;
  ModuleBank bank;
  Fixture() {
    GenerateOptions o;
    o.classes = {"PG", "WH"};
    o.azimuths_deg = {0};
    o.actions = 5;
    o.action.frames = 8;
    o.render.width = 24;
    o.render.height = 33;
    o.render.supersample = 1;
    o.seed = 4;
    o.threads = 2;
    data = GenerateDataset(o);
    BankSpec spec;
    spec.split = SplitOptions{2, 1, 2};
    spec.components = 6;
    spec.train.UseQuickGrid();
    spec.train.mdn.optimizer_options.max_iterations = 30;
    spec.train.mlp.optimizer_options.max_iterations = 30;
    bank = BuildBank(data, "small set", spec);
  }
};

const Fixture& Shared() {
  static const Fixture f;
  return f;
}

// D: the preset's unless the spec sets one (best 50, paper the paper's 30);
// the preset's is capped at the training images (32 here: 2 actions x 8
// frames x 2 classes), a D asked for beyond them is an error.
TEST(NormalizedBank, PresetsDAndItsCapOnSmallSets) {
  BankSpec spec;
  EXPECT_EQ(spec.Components(), 50);
  spec.train = BankPreset("paper");
  EXPECT_EQ(spec.Components(), 30);
  spec.train = BankPreset("no-features-50");
  EXPECT_EQ(spec.Components(), 30);
  spec.components = 12;
  EXPECT_EQ(spec.Components(), 12);

  BankSpec small;
  small.split = SplitOptions{2, 1, 2};
  small.train.augmentation.enabled = false;
  EXPECT_EQ(PrepareFeatures(Shared().data, "small set", small).extractor->output_dim(), 32);
  small.components = 20;
  EXPECT_EQ(PrepareFeatures(Shared().data, "small set", small).extractor->output_dim(), 20);
  small.components = 40;
  EXPECT_THROW(PrepareFeatures(Shared().data, "small set", small), Error);
}

TEST(NormalizedBank, PresetBestNormalisesAndThePaperDoesNot) {
  EXPECT_TRUE(BankPreset("best").normalization.enabled);
  EXPECT_FALSE(BankPreset("paper").normalization.enabled);
  EXPECT_FALSE(BankPreset("no-frame-normalisation").normalization.enabled);
  EXPECT_TRUE(BankPreset("best").augmentation.enabled);
  EXPECT_FALSE(BankPreset("paper").augmentation.enabled);
  EXPECT_FALSE(BankPreset("no-photometric-augmentation").augmentation.enabled);
  EXPECT_TRUE(BankPreset("no-photometric-augmentation").normalization.enabled);
  EXPECT_TRUE(Shared().bank.normalizer().enabled());
  EXPECT_EQ(Shared().bank.normalizer().width(), 24);
  EXPECT_EQ(Shared().bank.normalizer().height(), 33);
}

TEST(NormalizedBank, EstimateEqualsNormalisingFirstAndSurvivesSaving) {
  const Fixture& f = Shared();
  const size_t n = f.data.size(), p = f.data.pixels_per_image();
  const Estimates direct = f.bank.Estimate(f.data.images.data(), n);
  std::vector<uint8_t> normalized(n * p);
  for (size_t i = 0; i < n; ++i) f.bank.NormalizeFrame(f.data.image(i), 24, 33, normalized.data() + i * p, "frame");
  EstimateOptions already;
  already.frames_normalized = true;
  const Estimates first = f.bank.Estimate(normalized.data(), n, already);
  EXPECT_EQ(direct.angles, first.angles);
  EXPECT_EQ(direct.selected, first.selected);
  EXPECT_EQ(f.bank.Features(f.data.images.data(), n), direct.features);
  const ModuleBank back = ModuleBank::LoadFromBytes(f.bank.SaveToBytes(), "mem");
  ASSERT_TRUE(back.normalizer().enabled());
  EXPECT_EQ(back.normalizer().ToJson(), f.bank.normalizer().ToJson());
  EXPECT_EQ(back.Estimate(f.data.images.data(), n).angles, direct.angles);
  // Normalised frames are not the raw ones (the step does something).
  EXPECT_NE(normalized, f.data.images);
}

TEST(NormalizedBank, AFrameWithoutAHandIsAnErrorNamingIt) {
  const Fixture& f = Shared();
  const size_t p = f.data.pixels_per_image();
  std::vector<uint8_t> images(f.data.images.begin(), f.data.images.begin() + long(4 * p));
  std::fill(images.begin() + long(2 * p), images.begin() + long(3 * p), uint8_t(0));
  try {
    f.bank.Estimate(images.data(), 4);
    FAIL() << "a black frame must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("image 2: no hand found"), std::string::npos) << e.what();
  }
}

TEST(NormalizedBank, FormatThreeFilesLoadWithoutNormalisation) {
  // fuzz/corpus/archive/tiny.gtm was written by format 3 (before normalisation).
  const ModuleBank old = ModuleBank::Load(std::filesystem::path(GRASPTUNE_SOURCE_DIR) / "fuzz/corpus/archive/tiny.gtm");
  EXPECT_FALSE(old.normalizer().enabled());
  EXPECT_EQ(old.Estimate(std::vector<uint8_t>(size_t(old.pixels()), 0).data(), 1).size(), 1);  // raw: any frame
}

}  // namespace
}  // namespace grasptune
