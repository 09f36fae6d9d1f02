#include "grasp/grasp_class.h"

#include <gtest/gtest.h>

#include <set>

#include "util/error.h"

namespace grasptune {
namespace {

TEST(GraspClass, TableStartsWithThePapersClasses) {
  const auto& t = GraspClasses();
  ASSERT_GE(t.size(), 4u);
  EXPECT_EQ(t[0].name, "PG");
  EXPECT_EQ(t[1].name, "WH");
  EXPECT_EQ(t[0].shape, ObjectShape::kCylinder);
  EXPECT_EQ(t[1].shape, ObjectShape::kSphere);
  EXPECT_EQ(t[0].min_size_mm, 8);
  EXPECT_EQ(t[0].max_size_mm, 30);
  EXPECT_EQ(t[1].min_size_mm, 55);
  EXPECT_EQ(t[1].max_size_mm, 80);
  EXPECT_EQ(t[1].contact_digits.size(), 5u);
  EXPECT_TRUE(t[0].MakesContact(Digit::kThumb));
  EXPECT_TRUE(t[0].MakesContact(Digit::kIndex));
  EXPECT_FALSE(t[0].MakesContact(Digit::kPinky));
}

TEST(GraspClass, EntriesAreConsistent) {
  std::set<std::string> names;
  for (const GraspClass& g : GraspClasses()) {
    EXPECT_TRUE(names.insert(g.name).second) << g.name;
    EXPECT_FALSE(g.description.empty());
    EXPECT_GT(g.min_size_mm, 0);
    EXPECT_LE(g.min_size_mm, g.max_size_mm);
    if (g.shape == ObjectShape::kCylinder) {
      EXPECT_GT(g.cylinder_length_mm, g.max_size_mm) << g.name;
    }
    EXPECT_FALSE(g.contact_digits.empty());
    EXPECT_TRUE(WithinLimits(g.open)) << g.name;
    EXPECT_TRUE(WithinLimits(g.closed)) << g.name;
    EXPECT_EQ(GraspClassIndex(g.name), &g - &GraspClasses()[0]);
  }
}

TEST(GraspClass, UnknownNameListsKnownClasses) {
  try {
    FindGraspClass("XX");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'XX'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("PG"), std::string::npos) << msg;
    EXPECT_NE(msg.find("WH"), std::string::npos) << msg;
  }
  EXPECT_THROW(GraspClassIndex(""), Error);
  EXPECT_THROW(GraspClassIndex("pg"), Error);  // names are case-sensitive codes
}

TEST(GraspClass, ShapeNames) {
  EXPECT_STREQ(ObjectShapeToString(ObjectShape::kSphere), "sphere");
  EXPECT_STREQ(ObjectShapeToString(ObjectShape::kCylinder), "cylinder");
}

}  // namespace
}  // namespace grasptune
