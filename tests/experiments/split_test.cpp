#include "experiments/split.h"

#include <gtest/gtest.h>

#include <set>

#include "util/error.h"
#include "util/json_text.h"

namespace grasptune {
namespace {

TEST(Split, PartsAreDisjointSortedAndSized) {
  ActionSplit s = MakeSplit({{"PG", 20}, {"WH", 20}}, SplitOptions{}, 1);
  for (const std::string c : {"PG", "WH"}) {
    ASSERT_EQ(s.train.at(c).size(), 5u);
    ASSERT_EQ(s.validation.at(c).size(), 5u);
    ASSERT_EQ(s.test.at(c).size(), 10u);
    std::set<int> all;
    for (auto* part : {&s.train, &s.validation, &s.test}) {
      EXPECT_TRUE(std::is_sorted(part->at(c).begin(), part->at(c).end()));
      all.insert(part->at(c).begin(), part->at(c).end());
    }
    EXPECT_EQ(all.size(), 20u);  // every action used exactly once
    EXPECT_EQ(*all.rbegin(), 19);
    for (int a : s.test.at(c)) EXPECT_EQ(s.PartOf(c, a), SplitPart::kTest);
    for (int a : s.train.at(c)) EXPECT_EQ(s.PartOf(c, a), SplitPart::kTrain);
  }
  EXPECT_EQ(s.PartOf("XX", 0), SplitPart::kUnused);
}

TEST(Split, SeedDeterminesSplitAndClassesAreIndependent) {
  ActionSplit a = MakeSplit({{"PG", 20}, {"WH", 20}}, SplitOptions{}, 7);
  ActionSplit b = MakeSplit({{"PG", 20}, {"WH", 20}}, SplitOptions{}, 7);
  ActionSplit c = MakeSplit({{"PG", 20}, {"WH", 20}}, SplitOptions{}, 8);
  ActionSplit only_pg = MakeSplit({{"PG", 20}}, SplitOptions{}, 7);
  EXPECT_EQ(DumpJson(a.ToJson()), DumpJson(b.ToJson()));
  EXPECT_NE(a.train.at("PG"), c.train.at("PG"));
  EXPECT_EQ(a.train.at("PG"), only_pg.train.at("PG"));
  EXPECT_NE(a.train.at("PG"), a.train.at("WH"));  // not one shuffle for all classes
}

TEST(Split, KeepsItsBytes) {
  // The split of the code before its Fisher-Yates loop moved to
  // util/random_bits.h: the same seed still gives the same actions.
  ActionSplit s = MakeSplit({{"PG", 20}}, SplitOptions{}, 7);
  EXPECT_EQ(s.train.at("PG"), (std::vector<int>{3, 7, 9, 10, 12}));
  EXPECT_EQ(s.validation.at("PG"), (std::vector<int>{1, 8, 11, 18, 19}));
  EXPECT_EQ(s.test.at("PG"), (std::vector<int>{0, 2, 4, 5, 6, 13, 14, 15, 16, 17}));
}

TEST(Split, JsonRoundTrip) {
  ActionSplit a = MakeSplit({{"PG", 12}}, ParseSplit("3/4/5", "--split"), 3);
  ActionSplit b = ActionSplit::FromJson(a.ToJson(), "test");
  EXPECT_EQ(b.options.ToString(), "3/4/5");
  EXPECT_EQ(b.test, a.test);
  EXPECT_EQ(b.seed, 3u);
  EXPECT_THROW(ActionSplit::FromJson(nlohmann::json{{"split", 1}}, "test"), Error);
}

TEST(Split, BadInput) {
  EXPECT_THROW(ParseSplit("5/5", "--split"), Error);
  EXPECT_THROW(ParseSplit("5/0/10", "--split"), Error);
  EXPECT_THROW(ParseSplit("5/5/10x", "--split"), Error);
  EXPECT_THROW(MakeSplit({{"PG", 19}}, SplitOptions{}, 1), Error);
  try {
    MakeSplit({{"PG", 10}}, SplitOptions{}, 1);
    FAIL() << "no error for a class with too few actions";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PG"), std::string::npos);
  }
}

}  // namespace
}  // namespace grasptune
