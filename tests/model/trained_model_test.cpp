// The one layer under the command line, Python and the C++ API: typed model
// metadata read with errors naming the file and field, every model format
// loading, and frames of any size found or fitted as `estimate` does.
#include "model/trained_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>

#include "test_paths.h"
#include "util/error.h"
#include "util/json_text.h"

namespace grasptune {
namespace {

const std::filesystem::path kSource(GRASPTUNE_SOURCE_DIR);

std::string ErrorOf(const nlohmann::json& j) {
  try {
    ModelInfo::FromJson(j, "m.gtm");
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a grasptune::Error: ") + e.what();
  }
  return "";
}

TEST(ModelInfo, ReadsTheFieldsTrainWrites) {
  const TrainedModel m = LoadTrainedModel(kSource / "fuzz/corpus/archive/tiny.gtm");
  EXPECT_EQ(m.info.image_width * m.info.image_height, m.bank.pixels());
  EXPECT_EQ(m.info.classes, (std::vector<std::string>{"PG", "WH"}));
  EXPECT_EQ(m.info.views, std::vector<double>{0});
  EXPECT_EQ(m.info.components, 4);
  EXPECT_EQ(m.info.features, "pca");
  EXPECT_FALSE(m.info.split.sizes.empty());
  EXPECT_EQ(m.info.split.test.size(), 2u);
  EXPECT_TRUE(m.info.train_options.is_object());
  EXPECT_EQ(m.Classes(), m.info.classes);
  EXPECT_EQ(m.Views(), m.info.views);
}

TEST(ModelInfo, MissingOrMistypedFieldsAreErrorsNamingFileAndField) {
  const nlohmann::json good = LoadTrainedModel(kSource / "fuzz/corpus/archive/tiny.gtm").bank.info();
  ASSERT_EQ(ErrorOf(good), "");
  for (const char* field : {"image_width", "image_height", "classes", "views", "split", "train_options", "seed"}) {
    SCOPED_TRACE(field);
    nlohmann::json j = good;
    j.erase(field);
    const std::string e = ErrorOf(j);
    EXPECT_NE(e.find("m.gtm"), std::string::npos) << e;
    EXPECT_NE(e.find(field), std::string::npos) << e;
    j = good;
    j[field] = "wrong";
    if (std::string(field) == "features") continue;
    const std::string t = ErrorOf(j);
    EXPECT_NE(t.find("m.gtm"), std::string::npos) << t;
    EXPECT_NE(t.find(field), std::string::npos) << t;
  }
  nlohmann::json j = good;
  j["image_width"] = -3;
  EXPECT_NE(ErrorOf(j).find("positive"), std::string::npos);
  j = good;
  j["classes"] = {"PG", 7};
  EXPECT_NE(ErrorOf(j).find("classes"), std::string::npos);
  j = good;
  j["split"]["test"]["PG"] = "x";
  EXPECT_NE(ErrorOf(j).find("split.test.PG"), std::string::npos) << ErrorOf(j);
  EXPECT_NE(ErrorOf(nlohmann::json::array()).find("m.gtm"), std::string::npos);
}

TEST(ModelInfo, ASizeThatDisagreesWithTheExtractorIsAnError) {
  ModuleBank bank = ModuleBank::Load(kSource / "fuzz/corpus/archive/tiny.gtm");
  bank.info()["image_width"] = bank.info()["image_width"].get<int>() + 1;
  try {
    WrapTrainedModel(std::move(bank), "odd.gtm");
    FAIL() << "a size the extractor does not read must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("odd.gtm"), std::string::npos);
  }
}

TEST(TrainedModel, EveryModelFormatLoads) {
  for (const char* file : {"tests/bank/data/bank_format1.gtm", "tests/bank/data/bank_format2.gtm",
                           "fuzz/corpus/archive/tiny.gtm", "fuzz/corpus/archive/tiny-normalized.gtm"}) {
    SCOPED_TRACE(file);
    const TrainedModel m = LoadTrainedModel(kSource / file);
    EXPECT_GT(m.width(), 0);
    EXPECT_EQ(m.width() * m.height(), m.bank.pixels());
    EXPECT_FALSE(m.info.classes.empty());
  }
}

// A model that normalises finds the hand in a larger frame: the same frame
// pasted on black anywhere gives the same normalised pixels and estimate, and
// the box where it was pasted.
TEST(TrainedModel, LargeFramesAreFoundAsTheirHand) {
  const TrainedModel m = LoadTrainedModel(kSource / "fuzz/corpus/archive/tiny-normalized.gtm");
  ASSERT_TRUE(m.bank.normalizer().enabled());
  GrayImage frame(m.width(), m.height());
  // A bright blob (a "hand") on black.
  for (int y = m.height() / 4; y < 3 * m.height() / 4; ++y)
    for (int x = m.width() / 3; x < 2 * m.width() / 3 + 1; ++x) frame.at(x, y) = uint8_t(120 + (x * 7 + y * 3) % 90);
  ModelFrames small = NoFrames(m), large = NoFrames(m);
  AddFrame(m, frame, "small", &small);
  GrayImage big(4 * m.width(), 3 * m.height());
  const int ox = 2 * m.width() + 5, oy = m.height() + 3;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) big.at(ox + x, oy + y) = frame.at(x, y);
  AddFrame(m, big, "big", &large);
  ASSERT_TRUE(small.framing[0] && large.framing[0]);
  EXPECT_EQ(large.framing[0]->box_x, small.framing[0]->box_x + ox);
  EXPECT_EQ(large.framing[0]->box_y, small.framing[0]->box_y + oy);
  EXPECT_EQ(large.pixels, small.pixels);
  const ModelEstimate a = EstimateFrames(m, small, {}), b = EstimateFrames(m, large, {});
  EXPECT_EQ(a.estimates.angles, b.estimates.angles);
  // No hand at all: an error naming the frame.
  ModelFrames none = NoFrames(m);
  try {
    AddFrame(m, GrayImage(50, 40), "empty.png", &none);
    FAIL() << "a frame without a hand must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png"), std::string::npos) << e.what();
  }
}

TEST(TrainedModel, BadRequestsAreErrors) {
  const TrainedModel m = LoadTrainedModel(kSource / "fuzz/corpus/archive/tiny.gtm");
  ModelFrames f = NoFrames(m);
  AddFrame(m, GrayImage(m.width(), m.height()), "x", &f);
  ModelEstimateRequest r;
  r.soft = -1;
  EXPECT_THROW(EstimateFrames(m, f, r), Error);
  r.soft = 0.5;
  r.sequence_view_cost = 4;
  EXPECT_THROW(EstimateFrames(m, f, r), Error);
}

}  // namespace
}  // namespace grasptune
