#include <algorithm>

#include "features/autoassociative.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {
namespace {
// Rows per block: bounded memory for 13,230-pixel images, fixed so that the
// summation order never depends on the machine.
constexpr Eigen::Index kBlockRows = 128;
}  // namespace

AutoassociativeLoss::AutoassociativeLoss(const Eigen::Ref<const RowMatrixXf>& images,
                                         const Eigen::VectorXf& mean, int components)
    : images_(images), mean_(mean), components_(components) {
  if (images.cols() != mean.size())
    Fail("autoassociative loss: images have {} pixels, the mean has {}", images.cols(), mean.size());
  if (components < 1) Fail("autoassociative loss: components must be positive (got {})", components);
}

double AutoassociativeLoss::Compute(const Eigen::VectorXd& w, Eigen::VectorXd* g) const {
  const Eigen::Index p = images_.cols(), d = components_;
  GT_CHECK(w.size() == 2 * p * d);
  SingleThreadedEigen single_threaded;
  Eigen::Map<const Eigen::MatrixXd> w1(w.data(), d, p), w2(w.data() + d * p, p, d);
  Eigen::MatrixXd g1, g2;
  if (g) {
    g1 = Eigen::MatrixXd::Zero(d, p);
    g2 = Eigen::MatrixXd::Zero(p, d);
  }
  const Eigen::RowVectorXd mean = mean_.transpose().cast<double>();
  double loss = 0;
  Eigen::MatrixXd x, h, r, gh;
  for (Eigen::Index r0 = 0; r0 < images_.rows(); r0 += kBlockRows) {
    const Eigen::Index rows = std::min(kBlockRows, images_.rows() - r0);
    x = images_.middleRows(r0, rows).cast<double>();
    x.rowwise() -= mean;
    h.noalias() = x * w1.transpose();   // rows x D
    r.noalias() = h * w2.transpose();   // rows x P
    r -= x;
    loss += 0.5 * r.squaredNorm();
    if (!g) continue;
    g2.noalias() += r.transpose() * h;  // P x D
    gh.noalias() = r * w2;              // rows x D
    g1.noalias() += gh.transpose() * x; // D x P
  }
  if (g) {
    g->resize(w.size());
    Eigen::Map<Eigen::MatrixXd>(g->data(), d, p) = g1;
    Eigen::Map<Eigen::MatrixXd>(g->data() + d * p, p, d) = g2;
  }
  return loss;
}

}  // namespace grasptune
