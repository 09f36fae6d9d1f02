#include "dataset/generator.h"

#include <gtest/gtest.h>

#include <set>

#include "dataset/dataset_presets.h"
#include "grasp/grasp_class.h"
#include "util/error.h"
#include "../common/small_dataset.h"

namespace grasptune {
namespace {

// Small and fast: 2 classes x 2 actions x 2 views x 6 frames of 24x33 images.
GenerateOptions Small(int threads) {
  GenerateOptions o = test_support::SmallDatasetOptions({-40, 40}, 2, 6, 5);
  o.elevations_deg = {0};
  o.threads = threads;
  return o;
}

std::string ErrorOf(const GenerateOptions& o) {
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(GenerateDataset(o), Error);
  return why;
}

TEST(Generator, SameBytesWithOneAndTwoThreads) {
  const Dataset a = GenerateDataset(Small(1));
  const Dataset b = GenerateDataset(Small(2));
  EXPECT_EQ(a.images, b.images);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.grasp_class, b.grasp_class);
  EXPECT_EQ(a.generator_options_json, b.generator_options_json);
}

TEST(Generator, CountsLabelsAndOrder) {
  const GenerateOptions o = Small(0);
  GenerateSummary summary;
  long last_progress = 0;
  const Dataset d = GenerateDataset(o, &summary, [&](long done, long total) {
    EXPECT_GE(done, last_progress);
    EXPECT_EQ(total, 48);
    last_progress = done;
  });
  EXPECT_EQ(last_progress, 48);
  ASSERT_EQ(d.size(), 48u);
  EXPECT_EQ(summary.frames, 48);
  EXPECT_EQ(summary.actions, 4);
  EXPECT_GT(summary.frames_per_second(), 0);
  EXPECT_EQ(d.width, 24);
  EXPECT_EQ(d.height, 33);
  EXPECT_EQ(d.class_names, o.classes);
  EXPECT_EQ(d.joint_names.front(), "thumb_cmc_flex");
  EXPECT_EQ(d.seed, 5u);
  EXPECT_NO_THROW(d.Validate("generated"));
  // Order: class, action, view, frame.
  size_t i = 0;
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < 2; ++a)
      for (double az : o.azimuths_deg)
        for (int f = 0; f < 6; ++f, ++i) {
          EXPECT_EQ(d.grasp_class[i], c);
          EXPECT_EQ(d.action[i], a);
          EXPECT_EQ(d.view_azimuth_deg[i], float(az));
          EXPECT_EQ(d.view_elevation_deg[i], 0.0f);
          EXPECT_EQ(d.frame[i], f);
        }
  // Both views of a frame carry the same angles, but different pictures.
  EXPECT_EQ(d.angles(0), d.angles(6));
  EXPECT_NE(std::vector<uint8_t>(d.image(0), d.image(1)),
            std::vector<uint8_t>(d.image(6), d.image(7)));
  // Every frame shows a hand: some bright pixels, a black border.
  for (size_t k = 0; k < d.size(); ++k) {
    int lit = 0;
    for (size_t p = 0; p < d.pixels_per_image(); ++p) lit += d.image(k)[p] > 20;
    EXPECT_GT(lit, 20) << "frame " << k;
    EXPECT_EQ(d.image(k)[0], 0) << "frame " << k;
  }
}

TEST(Generator, ClassActionsDoNotDependOnTheOtherClasses) {
  GenerateOptions both = Small(0), only_wh = Small(0);
  only_wh.classes = {"WH"};
  const Dataset a = GenerateDataset(both), b = GenerateDataset(only_wh);
  ASSERT_EQ(b.size() * 2, a.size());
  const size_t half = b.size();
  for (size_t i = 0; i < half; ++i) ASSERT_EQ(a.angles(half + i), b.angles(i)) << i;
}

TEST(Generator, SeedChangesTheActions) {
  GenerateOptions o = Small(0);
  const Dataset a = GenerateDataset(o);
  o.seed = 6;
  const Dataset b = GenerateDataset(o);
  EXPECT_NE(a.joints, b.joints);
  EXPECT_NE(ActionSeed(1, "PG", 0), ActionSeed(1, "PG", 1));
  EXPECT_NE(ActionSeed(1, "PG", 0), ActionSeed(1, "WH", 0));
  EXPECT_NE(ActionSeed(1, "PG", 0), ActionSeed(2, "PG", 0));
}

TEST(Generator, RenderObjectAddsPixels) {
  GenerateOptions o = Small(0);
  o.classes = {"WH"};
  o.actions = 1;
  const Dataset hand_only = GenerateDataset(o);
  o.render_object = true;
  const Dataset with_object = GenerateDataset(o);
  EXPECT_EQ(hand_only.joints, with_object.joints);
  EXPECT_NE(hand_only.images, with_object.images);
  EXPECT_NE(with_object.generator_options_json, hand_only.generator_options_json);
}

TEST(Generator, BadOptionsAreErrors) {
  GenerateOptions o = Small(0);
  o.classes = {"PG", "XX"};
  std::string why = ErrorOf(o);
  EXPECT_NE(why.find("'XX'"), std::string::npos) << why;
  EXPECT_NE(why.find("WH"), std::string::npos) << "lists the known classes: " << why;
  o = Small(0);
  o.classes = {"PG", "PG"};
  ErrorOf(o);
  o = Small(0);
  o.azimuths_deg.clear();
  why = ErrorOf(o);
  EXPECT_NE(why.find("empty"), std::string::npos) << why;
  o = Small(0);
  o.actions = 0;
  ErrorOf(o);
  o = Small(0);
  o.action.frames = 0;
  ErrorOf(o);
  o = Small(0);
  o.render.width = 0;
  ErrorOf(o);
  o = Small(0);
  o.elevations_deg = {95};
  ErrorOf(o);
  o = Small(0);
  o.hand_path = "/nonexistent/hand.glb";
  EXPECT_TRUE(o.IsValid(nullptr));
  EXPECT_THROW(GenerateDataset(o), Error);
}

TEST(Generator, OptionsJsonNamesWhatChangesTheData) {
  GenerateOptions a = Small(1), b = Small(2);
  EXPECT_EQ(a.ToJson(), b.ToJson());  // threads do not change the data
  b.action.sensor_noise_deg = 2;
  EXPECT_NE(a.ToJson(), b.ToJson());
  EXPECT_NE(a.ToJson().find("\"seed\":5"), std::string::npos) << a.ToJson();
}

TEST(Generator, StoresEachActionsObject) {
  GenerateOptions o = Small(1);
  const Dataset d = GenerateDataset(o);
  ASSERT_EQ(d.objects.size(), 4u);  // 2 classes x 2 actions
  EXPECT_EQ(d.object_shape_names, (std::vector<std::string>{"sphere", "cylinder"}));
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < 2; ++a) {
      const ActionObject* obj = d.FindObject(c, a);
      ASSERT_NE(obj, nullptr);
      EXPECT_EQ(d.object_shape_names[obj->shape], c == 0 ? "cylinder" : "sphere");
      const double norm = std::hypot(obj->axis[0], obj->axis[1], obj->axis[2]);
      EXPECT_NEAR(norm, 1, 1e-5);
    }
  // Varied: sizes drawn per action from the class range.
  EXPECT_NE(d.FindObject(0, 0)->size_mm, d.FindObject(0, 1)->size_mm);
  EXPECT_GE(d.FindObject(1, 0)->size_mm, 55);
  EXPECT_LE(d.FindObject(1, 0)->size_mm, 80);
}

TEST(Generator, PaperPresetGraspsOnePenCupAndOneTennisBall) {
  GenerateOptions o = DatasetPreset("paper");
  EXPECT_EQ(o.action.protocol, GraspProtocol::kPaper);
  EXPECT_EQ(o.classes, (std::vector<std::string>{"PG", "WH"}));
  EXPECT_EQ(o.actions, 20);
  EXPECT_EQ(o.azimuths_deg.size(), 9u);
  const GenerateOptions small = Small(1);
  o.azimuths_deg = small.azimuths_deg;
  o.actions = 3;
  o.action.frames = small.action.frames;
  o.render = small.render;
  o.threads = 2;
  const Dataset d = GenerateDataset(o);
  ASSERT_EQ(d.objects.size(), 6u);
  std::set<std::array<float, 3>> centres;
  for (const ActionObject& obj : d.objects) {
    EXPECT_EQ(obj.size_mm, obj.grasp_class == 0 ? 80.f : 67.f);
    EXPECT_EQ(obj.length_mm, obj.grasp_class == 0 ? 100.f : 0.f);
    centres.insert(obj.center_mm);
  }
  EXPECT_EQ(centres.size(), 6u);  // the placement scatters per action
  EXPECT_NE(d.generator_options_json.find("\"dataset\":\"paper\""), std::string::npos);
  EXPECT_NE(d.generator_options_json.find("\"placement_mm\":5"), std::string::npos) << d.generator_options_json;
  // Same bytes whatever the thread count.
  o.threads = 1;
  const Dataset e = GenerateDataset(o);
  EXPECT_EQ(d.images, e.images);
  EXPECT_EQ(d.joints, e.joints);
  EXPECT_EQ(d.objects, e.objects);
}

TEST(Generator, PresetsAreNamedAndVariedIsTheDefault) {
  EXPECT_EQ(DatasetPresetNames(), (std::vector<std::string>{"paper", "varied"}));
  EXPECT_EQ(DatasetPreset("varied").ToJson(), GenerateOptions{}.ToJson());
  EXPECT_NE(DatasetPreset("paper").ToJson(), GenerateOptions{}.ToJson());
  try {
    DatasetPreset("papr");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("paper, varied"), std::string::npos) << e.what();
  }
  // The paper protocol holds PG and WH only.
  GenerateOptions o = DatasetPreset("paper");
  o.classes = {"PG", "LP"};
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("'LP' for the paper data set"), std::string::npos) << why;
}

}  // namespace
}  // namespace grasptune
