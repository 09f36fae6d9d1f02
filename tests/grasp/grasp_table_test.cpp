// The built-in grasp table read from data/grasp_classes.json, and users'
// tables: merging, and one validation error per kind of mistake.
#include "grasp/grasp_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grasp/action.h"
#include "grasp/grasp_table_json.h"
#include "util/error.h"
#include "util/json_text.h"
#include "../hand/hand_test_util.h"
#include "test_paths.h"

namespace grasptune {
namespace {

JointAngles Angles(std::initializer_list<double> v) {
  JointAngles a;
  int i = 0;
  for (double x : v) a[i++] = x;
  return a;
}

void ExpectAngles(const JointAngles& got, const JointAngles& want, const std::string& what) {
  for (int i = 0; i < kNumAngles; ++i) EXPECT_EQ(got[i], want[i]) << what << " angle " << i;
}

void ExpectSameClass(const GraspClass& a, const GraspClass& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.min_size_mm, b.min_size_mm);
  EXPECT_EQ(a.max_size_mm, b.max_size_mm);
  EXPECT_EQ(a.cylinder_length_mm, b.cylinder_length_mm);
  EXPECT_EQ(a.contact_digits, b.contact_digits);
  EXPECT_EQ(a.placement, b.placement);
  ExpectAngles(a.open, b.open, a.name + " open");
  ExpectAngles(a.closed, b.closed, a.name + " closed");
  EXPECT_EQ(a.wrap, b.wrap);
  EXPECT_EQ(a.proximal_first, b.proximal_first);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.object_offset_mm[i], b.object_offset_mm[i]) << a.name;
  for (int i = 0; i < 2; ++i) EXPECT_EQ(a.object_axis_deg[i], b.object_axis_deg[i]) << a.name;
  EXPECT_EQ(a.open_sd_deg, b.open_sd_deg);
  EXPECT_EQ(a.curl_sd_deg, b.curl_sd_deg);
  EXPECT_EQ(a.rest_sd_deg, b.rest_sd_deg);
}

const std::vector<Digit> kAll = {Digit::kThumb, Digit::kIndex, Digit::kMiddle, Digit::kRing, Digit::kPinky};

// The values of the C++ tables the JSON file replaced (grasp_class.cpp before
// it), written out here as they were: the JSON must give the same doubles.
TEST(GraspTable, BuiltinVariedPgAndWhAreTheFormerTable) {
  const GraspClass& pg = FindGraspClass("PG", GraspProtocol::kVaried);
  EXPECT_EQ(pg.description, "precision grip: thumb and index pads on a small cylinder (pen, pen-cup rim), 8-30 mm");
  EXPECT_EQ(pg.shape, ObjectShape::kCylinder);
  EXPECT_EQ(pg.min_size_mm, 8);
  EXPECT_EQ(pg.max_size_mm, 30);
  EXPECT_EQ(pg.cylinder_length_mm, 60);
  EXPECT_EQ(pg.contact_digits, (std::vector<Digit>{Digit::kThumb, Digit::kIndex}));
  EXPECT_EQ(pg.placement, Placement::kPads);
  ExpectAngles(pg.open, Angles({-5, 35, -5, -5, 10, 5, -3, 10, 10, 0, 15, 15, 0, 20, 20, 5}), "PG open");
  ExpectAngles(pg.closed, Angles({49.6, 18.3, 2, 2, 78.6, 56.8, -5.8, 30, 45, 0, 40, 55, 0, 50, 60, 0}), "PG closed");
  EXPECT_FALSE(pg.wrap);
  EXPECT_FALSE(pg.proximal_first);
  EXPECT_EQ(pg.object_offset_mm[0], 0);
  EXPECT_EQ(pg.object_axis_deg[0], 0);
  EXPECT_EQ(pg.open_sd_deg, 5);
  EXPECT_EQ(pg.curl_sd_deg, 8);
  EXPECT_EQ(pg.rest_sd_deg, 3);

  const GraspClass& wh = FindGraspClass("WH", GraspProtocol::kVaried);
  EXPECT_EQ(wh.shape, ObjectShape::kSphere);
  EXPECT_EQ(wh.min_size_mm, 55);
  EXPECT_EQ(wh.max_size_mm, 80);
  EXPECT_EQ(wh.cylinder_length_mm, 0);
  EXPECT_EQ(wh.contact_digits, kAll);
  EXPECT_EQ(wh.placement, Placement::kPalm);
  ExpectAngles(wh.open, Angles({-10, 35, 0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 5, 0, 0, 12}), "WH open");
  ExpectAngles(wh.closed, Angles({40, 30, 40, 80, 90, 110, 3, 90, 110, 0, 90, 110, 3, 90, 110, 8}), "WH closed");
  EXPECT_TRUE(wh.wrap);
  EXPECT_FALSE(wh.proximal_first);

  const GraspClass& lp = FindGraspClass("LP");
  EXPECT_EQ(lp.placement, Placement::kIndexSide);
  ExpectAngles(lp.closed, Angles({50, -10, 20, 20, 55, 75, 0, 70, 90, 0, 75, 90, 0, 80, 90, 0}), "LP closed");
  const GraspClass& mw = FindGraspClass("MW");
  EXPECT_EQ(mw.cylinder_length_mm, 140);
  EXPECT_TRUE(mw.wrap);
  ExpectAngles(mw.open, Angles({-10, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}), "MW open");
  std::vector<std::string> names;
  for (const GraspClass& g : GraspClasses()) names.push_back(g.name);
  EXPECT_EQ(names, (std::vector<std::string>{"PG", "WH", "LP", "MW"}));
}

TEST(GraspTable, BuiltinPaperPgAndWhAreTheFormerTable) {
  const GraspClass& pg = FindGraspClass("PG", GraspProtocol::kPaper);
  EXPECT_EQ(pg.description, "precision grip of one pen cup (80 mm cylinder): thumb pad against index and middle pads");
  EXPECT_EQ(pg.shape, ObjectShape::kCylinder);
  EXPECT_EQ(pg.min_size_mm, 80);
  EXPECT_EQ(pg.max_size_mm, 80);
  EXPECT_EQ(pg.cylinder_length_mm, 100);
  EXPECT_EQ(pg.contact_digits, (std::vector<Digit>{Digit::kThumb, Digit::kIndex, Digit::kMiddle}));
  EXPECT_EQ(pg.placement, Placement::kPads);
  ExpectAngles(pg.open, Angles({-10, 18, -10, -10, -5, 0, 4.0, -5, 0, 7.7, 15, 15, 0, 20, 20, 5}), "paper PG open");
  ExpectAngles(pg.closed, Angles({16.7, 31.7, 7.1, -3.0, 37.8, 21.1, 4.0, 50.0, 23.7, 7.7, 55, 65, 0, 60, 65, 0}),
               "paper PG closed");
  EXPECT_EQ(pg.object_offset_mm[0], 79.5);
  EXPECT_EQ(pg.object_offset_mm[1], 64.5);
  EXPECT_EQ(pg.object_offset_mm[2], 36.2);
  EXPECT_EQ(pg.object_axis_deg[0], 30.4);
  EXPECT_EQ(pg.object_axis_deg[1], -2.6);
  EXPECT_FALSE(pg.wrap);
  EXPECT_FALSE(pg.proximal_first);

  const GraspClass& wh = FindGraspClass("WH", GraspProtocol::kPaper);
  EXPECT_EQ(wh.description, "whole-hand grasp of one tennis ball (67 mm) wrapped against the palm");
  EXPECT_EQ(wh.shape, ObjectShape::kSphere);
  EXPECT_EQ(wh.min_size_mm, 67);
  EXPECT_EQ(wh.max_size_mm, 67);
  EXPECT_EQ(wh.contact_digits, kAll);
  EXPECT_EQ(wh.placement, Placement::kPalm);
  ExpectAngles(wh.open, Angles({-15, 10, 0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 5, 0, 0, 12}), "paper WH open");
  ExpectAngles(wh.closed, Angles({45, 45, 50, 80, 90, 110, 3, 90, 110, 0, 90, 110, 3, 90, 110, 8}), "paper WH closed");
  EXPECT_FALSE(wh.wrap);
  EXPECT_TRUE(wh.proximal_first);
  EXPECT_EQ(wh.object_offset_mm[0], 0);
  EXPECT_EQ(wh.object_offset_mm[1], 27);
  EXPECT_EQ(wh.object_offset_mm[2], 0);
  EXPECT_EQ(GraspClasses(GraspProtocol::kPaper).size(), 2u);
}

TEST(GraspTable, ClassJsonRoundTripsExactly) {
  for (GraspProtocol p : {GraspProtocol::kVaried, GraspProtocol::kPaper}) {
    nlohmann::json list = nlohmann::json::array();
    for (const GraspClass& g : GraspClasses(p)) list.push_back(GraspClassToJson(g));
    const nlohmann::json file = {{"format", 1}, {GraspProtocolToString(p), list}};
    const GraspTable back = ParseGraspTable(DumpJson(file), "round-trip.json");
    ASSERT_EQ(back.Classes(p).size(), GraspClasses(p).size());
    for (size_t i = 0; i < back.Classes(p).size(); ++i) ExpectSameClass(back.Classes(p)[i], GraspClasses(p)[i]);
  }
}

TEST(GraspTable, InstalledFileIsTheBuiltinTable) {
  const GraspTable file = ReadGraspTableFile(std::filesystem::path(GRASPTUNE_SOURCE_DIR) / "data/grasp_classes.json");
  for (GraspProtocol p : {GraspProtocol::kVaried, GraspProtocol::kPaper}) {
    ASSERT_EQ(file.Classes(p).size(), BuiltinGraspTable().Classes(p).size());
    for (size_t i = 0; i < file.Classes(p).size(); ++i)
      ExpectSameClass(file.Classes(p)[i], BuiltinGraspTable().Classes(p)[i]);
  }
}

TEST(GraspTable, ExampleFileAddsATripodThatGeneratesActions) {
  const GraspTable t = LoadGraspTable(std::filesystem::path(GRASPTUNE_SOURCE_DIR) / "examples/grasp_tripod.json");
  const GraspClass* tp = t.Find("TP", GraspProtocol::kVaried);
  ASSERT_NE(tp, nullptr);
  EXPECT_EQ(t.Find("TP", GraspProtocol::kPaper), nullptr);
  EXPECT_EQ(tp->shape, ObjectShape::kSphere);
  EXPECT_EQ(tp->contact_digits, (std::vector<Digit>{Digit::kThumb, Digit::kIndex, Digit::kMiddle}));
  // Added after the built-in classes, which are untouched.
  ASSERT_EQ(t.varied.size(), GraspClasses().size() + 1);
  EXPECT_EQ(&t.Get("TP", GraspProtocol::kVaried), &t.varied.back());
  for (size_t i = 0; i < GraspClasses().size(); ++i) ExpectSameClass(t.varied[i], GraspClasses()[i]);
  EXPECT_THROW(FindGraspClass("TP"), Error);  // the built-in table does not know it

  ActionOptions o;
  o.frames = 12;
  std::mt19937_64 rng(4);
  const GraspAction act = GenerateAction(TestHand(), *tp, o, rng);
  ASSERT_EQ(act.frames.size(), 12u);
  EXPECT_TRUE(WithinLimits(act.final_posture));
  EXPECT_GE(act.object.radius * 2000, 20 - 1e-9);
  EXPECT_LE(act.object.radius * 2000, 35 + 1e-9);
  // The three contact digits close onto the ball: flexed well beyond the preshape.
  EXPECT_GT(act.final_posture[kIndexMcp], tp->open[kIndexMcp] + 10);
  EXPECT_GT(act.final_posture[kMiddleMcp], tp->open[kMiddleMcp] + 10);
}

TEST(GraspTable, UserClassReplacesTheBuiltinOfTheSameName) {
  nlohmann::json pg = GraspClassToJson(FindGraspClass("PG"));
  pg["min_size_mm"] = 40;
  pg["max_size_mm"] = 50;
  pg["description"] = "a bigger PG";
  const nlohmann::json file = {{"format", 1}, {"varied", {pg}}};
  const GraspTable t = MergeGraspTables(BuiltinGraspTable(), ParseGraspTable(DumpJson(file), "big-pg.json"));
  ASSERT_EQ(t.varied.size(), GraspClasses().size());  // replaced, not added
  EXPECT_EQ(t.varied[0].name, "PG");                   // in its place
  EXPECT_EQ(t.varied[0].min_size_mm, 40);
  EXPECT_EQ(t.varied[0].max_size_mm, 50);
  EXPECT_EQ(t.varied[0].description, "a bigger PG");
  EXPECT_EQ(FindGraspClass("PG").min_size_mm, 8);  // the built-in table is unchanged
  ExpectSameClass(t.paper[0], FindGraspClass("PG", GraspProtocol::kPaper));  // and so is the other protocol

  ActionOptions o;
  o.frames = 8;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    std::mt19937_64 rng(seed);
    const double size_mm = GenerateAction(TestHand(), t.varied[0], o, rng).object.radius * 2000;
    EXPECT_GE(size_mm, 40 - 1e-9);
    EXPECT_LE(size_mm, 50 + 1e-9);
  }
}

TEST(GraspTable, ArrayPostureEqualsTheObjectForm) {
  nlohmann::json pg = GraspClassToJson(FindGraspClass("PG"));
  nlohmann::json open = nlohmann::json::array();
  for (auto name : AngleNames()) open.push_back(pg["open"][std::string(name)]);
  pg["open"] = open;
  const GraspTable t = ParseGraspTable(DumpJson(nlohmann::json({{"format", 1}, {"varied", {pg}}})), "a.json");
  ExpectAngles(t.varied[0].open, FindGraspClass("PG").open, "array form");
}

}  // namespace
}  // namespace grasptune
