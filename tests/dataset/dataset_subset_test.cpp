#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "dataset/dataset_subset.h"
#include "util/error.h"

namespace grasptune {
namespace {

// 2 classes x 3 actions x 2 views x 2 frames of 4x3 images, frame order as the
// generator's (class, action, view, frame); every pixel of row i is i, so a
// kept frame shows where it came from. One object per action.
Dataset Small() {
  Dataset d;
  d.width = 4;
  d.height = 3;
  d.class_names = {"PG", "WH"};
  for (auto name : AngleNames()) d.joint_names.emplace_back(name);
  d.object_shape_names = {"sphere", "cylinder"};
  int row = 0;
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < 3; ++a) {
      ActionObject o;
      o.grasp_class = c;
      o.action = a;
      o.shape = c;
      o.size_mm = 10.0f + float(3 * c + a);
      o.length_mm = c == 1 ? 50.0f : 0.0f;
      d.objects.push_back(o);
      for (float view : {-20.0f, 20.0f})
        for (int f = 0; f < 2; ++f, ++row) {
          d.images.insert(d.images.end(), 12, uint8_t(row));
          for (int j = 0; j < kNumAngles; ++j) d.joints.push_back(float(row) + 0.01f * float(j));
          d.grasp_class.push_back(c);
          d.action.push_back(a);
          d.frame.push_back(f);
          d.view_azimuth_deg.push_back(view);
          d.view_elevation_deg.push_back(0.0f);
        }
    }
  d.seed = 5;
  d.generator_options_json = R"({"dataset":"paper"})";
  d.Validate("small");
  return d;
}

TEST(DatasetSubset, KeepsTheSelectedFramesInOrderWithTheirLabelsAndObjects) {
  const Dataset d = Small();
  DatasetSelection s;
  s.classes = {"WH"};
  s.views = {20};
  s.actions = {0, 2};
  const Dataset out = SelectDataset(d, s, "small");
  ASSERT_EQ(out.size(), 4u);  // WH, actions 0 and 2, view 20, frames 0 and 1
  std::vector<int> source_rows;
  for (size_t i = 0; i < out.size(); ++i) {
    const int row = out.image(i)[0];
    source_rows.push_back(row);
    EXPECT_EQ(out.grasp_class[i], d.grasp_class[size_t(row)]);
    EXPECT_EQ(out.action[i], d.action[size_t(row)]);
    EXPECT_EQ(out.frame[i], d.frame[size_t(row)]);
    EXPECT_EQ(out.view_azimuth_deg[i], 20.0f);
    EXPECT_EQ(out.joints[i * kNumAngles + 3], d.joints[size_t(row) * kNumAngles + 3]);
    for (size_t p = 0; p < out.pixels_per_image(); ++p) EXPECT_EQ(out.image(i)[p], row);
  }
  EXPECT_EQ(source_rows, (std::vector<int>{14, 15, 22, 23}));
  EXPECT_EQ(out.class_names, d.class_names);  // indices still index every class
  ASSERT_EQ(out.objects.size(), 2u);
  EXPECT_EQ(out.objects[0], d.objects[3]);
  EXPECT_EQ(out.objects[1], d.objects[5]);
  EXPECT_EQ(out.seed, d.seed);
  EXPECT_EQ(out.generator_options_json, d.generator_options_json);
}

TEST(DatasetSubset, AnEmptyListKeepsEveryValue) {
  const Dataset d = Small();
  const Dataset all = SelectDataset(d, {}, "small");
  EXPECT_EQ(all.images, d.images);
  EXPECT_EQ(all.joints, d.joints);
  EXPECT_EQ(all.objects, d.objects);
  DatasetSelection views;
  views.views = {-20};
  const Dataset left = SelectDataset(d, views, "small");
  EXPECT_EQ(left.size(), d.size() / 2);
  std::set<std::tuple<int, int>> actions;
  for (size_t i = 0; i < left.size(); ++i) {
    EXPECT_EQ(left.view_azimuth_deg[i], -20.0f);
    actions.insert({left.grasp_class[i], left.action[i]});
  }
  EXPECT_EQ(actions.size(), 6u);
  EXPECT_EQ(left.objects, d.objects);
}

void ExpectError(const Dataset& d, const DatasetSelection& s, const std::string& part) {
  try {
    SelectDataset(d, s, "small.h5");
    FAIL() << "no error; expected one containing: " << part;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("small.h5"), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(DatasetSubset, ValuesTheDataSetLacksAreErrorsNamingIt) {
  const Dataset d = Small();
  DatasetSelection s;
  s.classes = {"LP"};
  ExpectError(d, s, "no grasp class 'LP' (classes: PG, WH)");
  s = {};
  s.views = {0};
  ExpectError(d, s, "no view 0 (views: -20, 20)");
  s = {};
  s.actions = {3};
  ExpectError(d, s, "no action 3 (actions: 0 to 2)");
}

TEST(DatasetSubset, ASelectionOfNoFrameIsAnError) {
  Dataset d = Small();
  // WH only ever seen from 20 degrees, PG only from -20.
  for (size_t i = 0; i < d.size(); ++i) d.view_azimuth_deg[i] = d.grasp_class[i] == 0 ? -20.0f : 20.0f;
  DatasetSelection s;
  s.classes = {"PG"};
  s.views = {20};
  ExpectError(d, s, "keeps no frame");
}

}  // namespace
}  // namespace grasptune
