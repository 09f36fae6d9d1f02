#pragma once
// Mini-batch bookkeeping shared by the network losses: a permutation of the
// samples (identity until shuffled) cut into consecutive batches.
#include <Eigen/Core>
#include <vector>

namespace grasptune {

int NumBatches(int samples, int batch_size);
// Columns of m (samples as columns) that form batch `batch` under `order`.
Eigen::MatrixXd GatherBatch(const Eigen::MatrixXd& m, const std::vector<int>& order, int batch,
                            int batch_size);
// Fisher-Yates permutation of 0..n-1 from `seed` (portable draws).
void ShuffleOrder(std::vector<int>& order, int n, unsigned long long seed);

}  // namespace grasptune
