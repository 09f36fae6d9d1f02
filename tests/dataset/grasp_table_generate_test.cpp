// Generating with a user's grasp table (GenerateOptions::grasp_table).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "dataset/generator.h"
#include "grasp/grasp_table_json.h"
#include "util/error.h"
#include "util/json_text.h"
#include "test_paths.h"
#include "../common/small_dataset.h"

namespace grasptune {
namespace {

std::shared_ptr<const GraspTable> Tripod() {
  return std::make_shared<const GraspTable>(
      LoadGraspTable(std::filesystem::path(GRASPTUNE_SOURCE_DIR) / "examples/grasp_tripod.json"));
}

GenerateOptions Small(std::vector<std::string> classes, int threads = 1) {
  GenerateOptions o = test_support::SmallDatasetOptions({0, 40}, 2, 5, 7, std::move(classes));
  o.threads = threads;
  return o;
}

// The frames of class `c` (images and joints) of a data set in file order.
std::vector<float> JointsOf(const Dataset& d, int c) {
  std::vector<float> out;
  for (size_t i = 0; i < d.size(); ++i)
    if (d.grasp_class[i] == c) out.insert(out.end(), d.joints.begin() + i * kNumAngles, d.joints.begin() + (i + 1) * kNumAngles);
  return out;
}

TEST(GraspTableGenerate, UserClassGeneratesAndIsRecorded) {
  GenerateOptions o = Small({"PG", "TP"});
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));  // TP is not built in
  EXPECT_NE(why.find("unknown grasp class 'TP'"), std::string::npos) << why;
  o.grasp_table = Tripod();
  ASSERT_TRUE(o.IsValid(&why)) << why;
  const Dataset d = GenerateDataset(o);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"PG", "TP"}));
  EXPECT_EQ(d.size(), 2u * 2 * 2 * 5);
  const auto j = ParseJson(d.generator_options_json);
  ASSERT_TRUE(j.contains("grasp_classes")) << d.generator_options_json;
  ASSERT_EQ(j["grasp_classes"].size(), 2u);
  EXPECT_EQ(j["grasp_classes"][1]["name"].get<std::string>(), "TP");
  EXPECT_EQ(j["grasp_classes"][1]["min_size_mm"].get<double>(), 20.0);
  // The stored definitions are a table file of their own: they parse back.
  const GraspTable back =
      ParseGraspTable(DumpJson(nlohmann::json({{"format", 1}, {"varied", j["grasp_classes"]}})), "stored");
  EXPECT_EQ(back.varied[1].contact_digits, o.grasp_table->Get("TP", GraspProtocol::kVaried).contact_digits);

  // Same bytes whatever the thread count; PG as without the table.
  GenerateOptions two = o;
  two.threads = 2;
  const Dataset d2 = GenerateDataset(two);
  EXPECT_EQ(d.images, d2.images);
  EXPECT_EQ(d.joints, d2.joints);
  const Dataset builtin = GenerateDataset(Small({"PG"}));
  EXPECT_EQ(JointsOf(d, 0), JointsOf(builtin, 0));
}

TEST(GraspTableGenerate, BuiltinOptionsJsonIsUnchanged) {
  const GenerateOptions o = Small({"PG", "WH"});
  EXPECT_EQ(o.ToJson().find("grasp_classes"), std::string::npos) << o.ToJson();
  GenerateOptions with = o;
  with.grasp_table = Tripod();
  EXPECT_NE(with.ToJson(), o.ToJson());  // a different cache key in reproduce
}

TEST(GraspTableGenerate, ReplacedClassChangesTheData) {
  nlohmann::json pg = GraspClassToJson(FindGraspClass("PG"));
  pg["min_size_mm"] = 24;
  pg["max_size_mm"] = 26;
  GenerateOptions o = Small({"PG"});
  const Dataset before = GenerateDataset(o);
  o.grasp_table = std::make_shared<const GraspTable>(MergeGraspTables(
      BuiltinGraspTable(), ParseGraspTable(DumpJson(nlohmann::json({{"format", 1}, {"varied", {pg}}})), "pg.json")));
  const Dataset after = GenerateDataset(o);
  EXPECT_NE(before.joints, after.joints);
  ASSERT_EQ(after.objects.size(), 2u);
  for (const ActionObject& a : after.objects) {
    EXPECT_GE(a.size_mm, 24 - 1e-3);
    EXPECT_LE(a.size_mm, 26 + 1e-3);
  }
}

}  // namespace
}  // namespace grasptune
