// The full-batch losses are evaluated over fixed blocks of samples on
// several threads: the same bytes with any thread count, and the sum of the
// losses of the blocks' samples taken alone.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

#include "nn/blocked_loss.h"
#include "nn/mdn.h"
#include "nn/mlp.h"
#include "test_problems.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

using testing::NormalMatrix;

// 1,000 samples: 4 blocks, the last one short.
constexpr int kSamples = 1000;
static_assert(kSamples > 3 * kLossBlockSamples && kSamples < 4 * kLossBlockSamples);

struct Evaluation {
  double loss;
  Eigen::VectorXd gradient;
};

template <typename Loss>
Evaluation EvaluateWithThreads(const Loss& loss, const Eigen::VectorXd& w, int threads) {
  const test_support::ScopedThreadCount count(threads);
  Evaluation e;
  e.loss = loss.EvaluateWithGradient(w, &e.gradient);
  return e;
}

template <typename Loss>
void ExpectSameBytesWithAnyThreadCount(const Loss& loss, const Eigen::VectorXd& w) {
  const Evaluation one = EvaluateWithThreads(loss, w, 1);
  for (int threads : {2, 3}) {
    const Evaluation e = EvaluateWithThreads(loss, w, threads);
    EXPECT_EQ(e.loss, one.loss) << threads << " threads";
    ASSERT_EQ(e.gradient.size(), one.gradient.size());
    EXPECT_TRUE((e.gradient.array() == one.gradient.array()).all()) << threads << " threads";
  }
  EXPECT_EQ(loss.Evaluate(w), one.loss);  // the loss alone is the same sum
}

// The blocked sum equals the losses of two parts of the samples evaluated alone.
template <typename Loss>
void ExpectSumOfParts(const Loss& whole, const Loss& first, const Loss& second, const Eigen::VectorXd& w) {
  Eigen::VectorXd g, g1, g2;
  const double all = whole.EvaluateWithGradient(w, &g);
  const double parts = first.EvaluateWithGradient(w, &g1) + second.EvaluateWithGradient(w, &g2);
  EXPECT_NEAR(all, parts, 1e-10 * std::abs(all));
  EXPECT_LT((g - g1 - g2).lpNorm<Eigen::Infinity>(), 1e-10 * g.lpNorm<Eigen::Infinity>());
}

TEST(BlockedLoss, MdnIsTheSameBytesWithAnyThreadCountAndSumsItsBlocks) {
  std::mt19937_64 rng(11);
  Mdn mdn(5, 6, 3, 4);
  const Eigen::MatrixXd x = NormalMatrix(kSamples, 5, rng), t = NormalMatrix(kSamples, 4, rng);
  mdn.Init(t, rng);
  const MdnLoss loss(mdn, x, t);
  ExpectSameBytesWithAnyThreadCount(loss, mdn.parameters());
  ExpectSumOfParts(loss, MdnLoss(mdn, x.topRows(500), t.topRows(500)), MdnLoss(mdn, x.bottomRows(500), t.bottomRows(500)),
                   mdn.parameters());
}

TEST(BlockedLoss, MlpIsTheSameBytesWithAnyThreadCountAndSumsItsBlocks) {
  std::mt19937_64 rng(12);
  Mlp mlp({4, 7, 6});
  mlp.InitRandom(rng);
  const Eigen::MatrixXd x = NormalMatrix(kSamples, 4, rng), t = NormalMatrix(kSamples, 6, rng);
  const MlpLoss loss(mlp, x, t);
  ExpectSameBytesWithAnyThreadCount(loss, mlp.parameters());
  ExpectSumOfParts(loss, MlpLoss(mlp, x.topRows(300), t.topRows(300)), MlpLoss(mlp, x.bottomRows(700), t.bottomRows(700)),
                   mlp.parameters());
}

TEST(BlockedLoss, BlocksAreFixedBySampleCountAlone) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> seen;
  std::mutex mu;
  BlockedLoss(kSamples, nullptr, [&](Eigen::Index begin, Eigen::Index count, Eigen::VectorXd*) {
    std::lock_guard<std::mutex> lock(mu);
    seen.emplace_back(begin, count);
    return 0.0;
  });
  std::sort(seen.begin(), seen.end());
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], std::make_pair(Eigen::Index(0), kLossBlockSamples));
  EXPECT_EQ(seen[3], std::make_pair(3 * kLossBlockSamples, kSamples - 3 * kLossBlockSamples));
  int calls = 0;
  BlockedLoss(kLossBlockSamples, nullptr, [&](Eigen::Index begin, Eigen::Index count, Eigen::VectorXd*) {
    ++calls;
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(count, kLossBlockSamples);
    return 0.0;
  });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace grasptune
