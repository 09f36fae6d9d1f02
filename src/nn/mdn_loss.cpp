#include "nn/batching.h"
#include "nn/blocked_loss.h"
#include "nn/mdn.h"
#include "nn/mdn_core.h"
#include "nn/mlp_core.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {
namespace {

double Nll(const MdnSizes& m, int num_parameters, const Eigen::VectorXd& w, const Eigen::MatrixXd& x,
           const Eigen::MatrixXd& t, Eigen::VectorXd* g) {
  GT_CHECK(w.size() == num_parameters);
  const MdnShape shape{m.kernels, m.outputs, m.sigma_floor};
  return BlockedLoss(x.cols(), g, [&](Eigen::Index begin, Eigen::Index count, Eigen::VectorXd* block_g) {
    SingleThreadedEigen single_threaded;
    thread_local MlpActivations acts[2];
    thread_local Eigen::MatrixXd dys[2];
    MlpActivations& act = acts[BlockScratchSlot(count)];
    Eigen::MatrixXd& dy = dys[BlockScratchSlot(count)];
    const auto xb = x.middleCols(begin, count);
    const auto tb = t.middleCols(begin, count);
    MdnForward(m.inputs, m.hidden, shape, w.data(), xb, &act);
    if (!block_g) return MdnOutputLoss(shape, act.output, tb, nullptr);
    const double loss = MdnOutputLoss(shape, act.output, tb, &dy);
    MlpBackward({m.inputs, m.hidden, shape.rows()}, w.data(), xb, act, dy, block_g);
    return loss;
  });
}

}  // namespace

MdnLoss::MdnLoss(const Mdn& model, Eigen::MatrixXd x, Eigen::MatrixXd t)
    : sizes_(MdnSizes::Of(model)), num_parameters_(model.num_parameters()) {
  if (x.rows() != t.rows()) Fail("MDN loss: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.cols() != model.inputs()) Fail("MDN loss: inputs have {} columns, the network expects {}", x.cols(), model.inputs());
  if (t.cols() != model.outputs()) Fail("MDN loss: targets have {} columns, the network has {} outputs", t.cols(), model.outputs());
  // Stored transposed: samples as columns, the layout of the batch products.
  x_ = x.transpose();
  t_ = t.transpose();
}

double MdnLoss::Evaluate(const Eigen::VectorXd& w) const { return Nll(sizes_, num_parameters_, w, x_, t_, nullptr); }

double MdnLoss::EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const {
  return Nll(sizes_, num_parameters_, w, x_, t_, g);
}

int MdnLoss::num_batches(int batch_size) const { return NumBatches(int(x_.cols()), batch_size); }

double MdnLoss::EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order, int batch,
                                          int batch_size, Eigen::VectorXd* g) const {
  return Nll(sizes_, num_parameters_, w, GatherBatch(x_, order, batch, batch_size),
             GatherBatch(t_, order, batch, batch_size), g);
}

}  // namespace grasptune
