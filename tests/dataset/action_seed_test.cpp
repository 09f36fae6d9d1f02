#include <gtest/gtest.h>

#include "dataset/generator.h"

namespace grasptune {
namespace {

TEST(ActionSeed, KeepsItsBytes) {
  // Values from the generator's own SplitMix64 copy, before it was merged
  // into util/random_bits.h: every generated data set keeps its seeds.
  EXPECT_EQ(ActionSeed(3, "PG", 5), 1730878104275733574ull);
  EXPECT_EQ(ActionSeed(0, "WH", 0), 11933964496827605947ull);
}

}  // namespace
}  // namespace grasptune
