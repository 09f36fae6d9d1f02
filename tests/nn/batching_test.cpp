#include "nn/batching.h"

#include <gtest/gtest.h>

namespace grasptune {
namespace {

TEST(Batching, ShuffleOrderKeepsItsBytes) {
  // Mini-batch order from the code before the shuffle moved to
  // util/random_bits.h: the same seed still gives the same permutation.
  std::vector<int> order;
  ShuffleOrder(order, 10, 99);
  EXPECT_EQ(order, (std::vector<int>{1, 9, 6, 7, 2, 3, 0, 5, 8, 4}));
  ShuffleOrder(order, 1, 5);
  EXPECT_EQ(order, std::vector<int>{0});
}

}  // namespace
}  // namespace grasptune
