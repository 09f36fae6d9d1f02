#include "nn/batching.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "nn/random.h"
#include "util/random_bits.h"
#include "util/error.h"

namespace grasptune {

int NumBatches(int samples, int batch_size) {
  GT_CHECK(batch_size > 0);
  return std::max(1, (samples + batch_size - 1) / batch_size);
}

Eigen::MatrixXd GatherBatch(const Eigen::MatrixXd& m, const std::vector<int>& order, int batch,
                            int batch_size) {
  const int n = int(m.cols());
  const int begin = std::min(n, batch * batch_size), end = std::min(n, begin + batch_size);
  Eigen::MatrixXd out(m.rows(), end - begin);
  for (int j = begin; j < end; ++j) out.col(j - begin) = m.col(order.empty() ? j : order[j]);
  return out;
}

void ShuffleOrder(std::vector<int>& order, int n, unsigned long long seed) {
  order.resize(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  FisherYatesShuffle(order, [&rng](uint64_t k) { return UniformIndex(rng, int(k)); });
}

}  // namespace grasptune
