#include "features/pca.h"

#include <Eigen/Dense>
#include <cmath>

#include "features/image_checks.h"
#include "features/top_eigen.h"
#include "nn/random.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {
namespace {

// Orthonormalises the rows of b in place (modified Gram-Schmidt in double).
// A row with (numerically) no length left, i.e. a zero-variance direction, is
// replaced by a random direction orthogonal to the others so the basis stays
// orthonormal.
void OrthonormalizeRows(Eigen::MatrixXd& b, std::mt19937_64& rng) {
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    const double original = b.row(i).norm();
    for (int pass = 0; pass < 2; ++pass)
      for (Eigen::Index j = 0; j < i; ++j) b.row(i) -= b.row(i).dot(b.row(j)) * b.row(j);
    double len = b.row(i).norm();
    while (!(len > 1e-6 * std::max(original, 1e-300)) || !std::isfinite(len)) {
      for (Eigen::Index c = 0; c < b.cols(); ++c) b(i, c) = Normal(rng);
      for (int pass = 0; pass < 2; ++pass)
        for (Eigen::Index j = 0; j < i; ++j) b.row(i) -= b.row(i).dot(b.row(j)) * b.row(j);
      len = b.row(i).norm();
    }
    b.row(i) /= len;
  }
}

// B B^T in double (m x m, m = B.rows()), from float products made one block
// of 256 columns at a time: only the lower triangle is computed, then
// mirrored. Peak memory is the double result plus one m x 256 float block.
template <typename B>
Eigen::MatrixXd LowerGramToDouble(const B& b) {
  const Eigen::Index m = b.rows();
  constexpr Eigen::Index kBlock = 256;
  Eigen::MatrixXd out(m, m);
  Eigen::MatrixXf block;
  for (Eigen::Index j0 = 0; j0 < m; j0 += kBlock) {
    const Eigen::Index cols = std::min(kBlock, m - j0), rows = m - j0;
    block.resize(rows, cols);
    block.noalias() = b.middleRows(j0, rows) * b.middleRows(j0, cols).transpose();
    out.block(j0, j0, rows, cols) = block.cast<double>();
  }
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = j + 1; i < m; ++i) out(j, i) = out(i, j);
  return out;
}

}  // namespace

void Pca::Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) {
  CheckImages("PCA", images);
  const Eigen::Index n = images.rows(), p = images.cols();
  if (components_ < 1) Fail("PCA: number of components must be positive (got {})", components_);
  if (components_ > std::min(n, p))
    Fail("PCA: {} components requested but the {} images of {} pixels give at most {}", components_, n,
         p, std::min(n, p));
  SingleThreadedEigen single_threaded;  // same bytes whatever the thread count
  mean_ = ColumnMeans(images);
  RowMatrixXf centred = images.rowwise() - mean_.transpose();
  Eigen::MatrixXd basis;  // D x P
  const bool gram = form_ == Form::kGram || (form_ == Form::kAuto && n <= p);
  // B B^T with B = Xc (N x P, Gram form) or Xc^T (P x N, covariance form).
  Eigen::MatrixXd g = gram ? LowerGramToDouble(centred) : LowerGramToDouble(centred.transpose());
  const double total = g.trace();
  TopEigen top = TopEigenpairs(g, components_, rng, eigen_options_);
  if (!top.converged)
    Fail("PCA: the top {} eigenvectors of the {}x{} {} matrix did not converge in {} iterations "
         "(residual {:.3g}, tolerance {:.3g})",
         components_, g.rows(), g.rows(), gram ? "Gram" : "covariance", top.iterations, top.residual,
         eigen_options_.tolerance);
  g = Eigen::MatrixXd();  // free the m x m matrix before the basis is formed
  const Eigen::VectorXd values = top.values;
  if (gram) {
    // Eigenvectors u of the Gram matrix give basis rows u^T Xc / sqrt(lambda).
    Eigen::MatrixXf u = top.vectors.transpose().cast<float>();  // D x N
    basis = (u * centred).cast<double>();
  } else {
    basis = top.vectors.transpose();
  }
  // The float products leave rows orthonormal only to ~1e-6; clean them.
  OrthonormalizeRows(basis, rng);
  basis_ = basis.cast<float>();
  evr_ = total > 0 ? Eigen::VectorXd(values.cwiseMax(0.0) / total) : Eigen::VectorXd::Zero(components_);
  projected_mean_ = basis_ * mean_;
}

void Pca::Transform(const Eigen::Ref<const RowMatrixXf>& images, Eigen::Ref<RowMatrixXf> features) const {
  CheckTransformShapes("PCA transform", images, features, input_dim(), components_);
  SingleThreadedEigen single_threaded;
  // (X - 1 mean^T) B^T as one GEMM plus a rank-one correction.
  features.noalias() = images * basis_.transpose();
  features.rowwise() -= projected_mean_.transpose();
}

RowMatrixXf Pca::Reconstruct(const Eigen::Ref<const RowMatrixXf>& features) const {
  if (features.cols() != components_)
    Fail("PCA reconstruct: features have {} columns, the PCA has {} components", features.cols(), components_);
  if (mean_.size() == 0) Fail("PCA reconstruct: the PCA is not fitted");
  SingleThreadedEigen single_threaded;
  RowMatrixXf out = features * basis_;
  out.rowwise() += mean_.transpose();
  return out;
}

void Pca::Save(ArchiveWriter& out) const {
  out.I64("components", components_);
  out.MatrixF("mean", mean_);
  out.MatrixF("basis", Eigen::MatrixXf(basis_));
  out.VectorD("explained_variance_ratio", evr_);
}

std::unique_ptr<Pca> Pca::Load(ArchiveReader& in) {
  const int64_t d = in.I64("components");
  if (d < 1 || d > 1000000) Fail("model file '{}': invalid PCA component count {}", in.source(), d);
  auto pca = std::make_unique<Pca>(static_cast<int>(d));
  Eigen::MatrixXf mean = in.MatrixF("mean");
  Eigen::MatrixXf basis = in.MatrixF("basis");
  Eigen::VectorXd evr = in.VectorD("explained_variance_ratio");
  if (mean.cols() != 1 || basis.rows() != d || basis.cols() != mean.rows() || evr.size() != d)
    Fail("model file '{}': PCA fields have inconsistent shapes", in.source());
  if (!mean.allFinite() || !basis.allFinite() || !evr.allFinite())
    Fail("model file '{}': PCA fields are not finite", in.source());
  pca->mean_ = mean.col(0);
  pca->basis_ = basis;
  pca->evr_ = evr;
  pca->projected_mean_ = pca->basis_ * pca->mean_;
  return pca;
}

}  // namespace grasptune
