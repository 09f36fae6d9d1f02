#include "util/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "nn/random.h"
#include "util/error.h"
#include "util/random_bits.h"

namespace grasptune {
namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
  for (int threads : {0, 1, 2, 3}) {
    std::vector<std::atomic<int>> hits(1000);
    ParallelFor(1000, threads, [&](long i) { hits[i]++; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads << " threads";
  }
  ParallelFor(0, 2, [](long) { FAIL() << "no index to run"; });
}

TEST(ParallelFor, CarriesTheExceptionOutWithItsTypeAndMessage) {
  for (int threads : {1, 2, 4}) {
    try {
      ParallelFor(200, threads, [](long i) {
        if (i == 57) Fail("index {} failed", i);
      });
      FAIL() << "no exception";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "index 57 failed");
    }
    EXPECT_THROW(ParallelFor(10, threads, [](long) { throw std::bad_alloc(); }), std::bad_alloc);
  }
  // Nested inside another thread's loop: still one exception, on the caller.
  EXPECT_THROW(ParallelFor(4, 2, [](long) { ParallelFor(4, 2, [](long j) { if (j == 3) Fail("inner"); }); }),
               Error);
}

// The integer primitives keep the bytes they had as separate copies (values
// from the code before they were merged into util/random_bits.h).
TEST(RandomBits, SameValuesAsBefore) {
  EXPECT_EQ(SplitMix64(0), 16294208416658607535ull);  // the published first output
  EXPECT_EQ(MixSeed(0, 0), 16294208416658607535ull);
  EXPECT_EQ(MixSeed(0, 7), 14232521865600346940ull);
  EXPECT_EQ(MixSeed(1, 1), 13757245211066428519ull);
  EXPECT_EQ(MixSeed(12345, 0), 2454886589211414944ull);
  EXPECT_EQ(MixSeed(12345, 7), 7959005890829367068ull);
  std::vector<int> order(10);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(99);
  FisherYatesShuffle(order, [&rng](uint64_t k) { return UniformIndex(rng, int(k)); });
  EXPECT_EQ(order, (std::vector<int>{1, 9, 6, 7, 2, 3, 0, 5, 8, 4}));
  std::vector<int> one{5}, none;
  FisherYatesShuffle(one, [](uint64_t) -> uint64_t { ADD_FAILURE() << "no draw for one element"; return 0; });
  FisherYatesShuffle(none, [](uint64_t) -> uint64_t { ADD_FAILURE() << "no draw for none"; return 0; });
  EXPECT_EQ(one, std::vector<int>{5});
}

}  // namespace
}  // namespace grasptune
