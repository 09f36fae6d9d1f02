#include <cmath>

#include "nn/batching.h"
#include "nn/blocked_loss.h"
#include "nn/mlp.h"
#include "nn/mlp_core.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {
namespace {

double SumOfSquares(const std::vector<int>& sizes, const Eigen::VectorXd& w, const Eigen::MatrixXd& x,
                    const Eigen::MatrixXd& t, Eigen::VectorXd* g) {
  GT_CHECK(w.size() == MlpParameterCount(sizes));
  return BlockedLoss(x.cols(), g, [&](Eigen::Index begin, Eigen::Index count, Eigen::VectorXd* block_g) {
    SingleThreadedEigen single_threaded;
    thread_local MlpActivations acts[2];
    thread_local Eigen::MatrixXd residuals[2];
    MlpActivations& act = acts[BlockScratchSlot(count)];
    Eigen::MatrixXd& residual = residuals[BlockScratchSlot(count)];
    const auto xb = x.middleCols(begin, count);
    MlpForward(sizes, w.data(), xb, &act);
    residual = act.output - t.middleCols(begin, count);
    const double loss = 0.5 * residual.squaredNorm();
    if (block_g) MlpBackward(sizes, w.data(), xb, act, residual, block_g);
    return loss;
  });
}

}  // namespace

MlpLoss::MlpLoss(const Mlp& model, Eigen::MatrixXd x, Eigen::MatrixXd t)
    : sizes_(model.layer_sizes()), num_parameters_(model.num_parameters()) {
  const auto& s = model.layer_sizes();
  if (s.empty()) Fail("MLP loss: the network has no layers");
  if (x.rows() != t.rows()) Fail("MLP loss: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.cols() != s.front()) Fail("MLP loss: inputs have {} columns, the network expects {}", x.cols(), s.front());
  if (t.cols() != s.back()) Fail("MLP loss: targets have {} columns, the network expects {}", t.cols(), s.back());
  // Stored transposed: samples as columns, the layout of the batch products.
  x_ = x.transpose();
  t_ = t.transpose();
}

double MlpLoss::Evaluate(const Eigen::VectorXd& w) const { return SumOfSquares(sizes_, w, x_, t_, nullptr); }

double MlpLoss::EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const {
  return SumOfSquares(sizes_, w, x_, t_, g);
}

int MlpLoss::num_batches(int batch_size) const { return NumBatches(int(x_.cols()), batch_size); }

double MlpLoss::EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order, int batch,
                                          int batch_size, Eigen::VectorXd* g) const {
  return SumOfSquares(sizes_, w, GatherBatch(x_, order, batch, batch_size), GatherBatch(t_, order, batch, batch_size),
                      g);
}

}  // namespace grasptune
