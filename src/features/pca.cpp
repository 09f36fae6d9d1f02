#include "features/pca.h"

#include <Eigen/Dense>
#include <omp.h>

#include <cmath>
#include <utility>
#include <vector>

#include "features/image_checks.h"
#include "features/integer_gram.h"
#include "features/top_eigen.h"
#include "nn/random.h"
#include "nn/single_thread.h"
#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Orthonormalises the rows of b in place (modified Gram-Schmidt in double).
// A row with (numerically) no length left, i.e. a zero-variance direction, is
// replaced by a random direction orthogonal to the others so the basis stays
// orthonormal. Row-major, so every dot product runs over contiguous memory.
void OrthonormalizeRows(RowMatrixXd& b, std::mt19937_64& rng) {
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

// A fixed split of [0, size) into count pieces of at most `target`, each a
// multiple of 8 long but the last. It depends only on size and target, never
// on the thread count, which is what keeps the bytes the same.
struct Blocks {
  Blocks(Eigen::Index size, Eigen::Index target) : size(size) {
    count = std::max<Eigen::Index>(1, (size + target - 1) / target);
    step = ((size + count - 1) / count + 7) / 8 * 8;
    count = (size + step - 1) / step;
  }
  Eigen::Index begin(Eigen::Index i) const { return i * step; }
  Eigen::Index length(Eigen::Index i) const { return std::min(step, size - i * step); }
  Eigen::Index size, count, step;
};

// The lower-triangle tiles (row block >= column block) of an m x m matrix
// cut by `blocks`: the off-diagonal ones first (full products), then the
// diagonal ones (half the work each), so a dynamic schedule ends balanced.
std::vector<std::pair<Eigen::Index, Eigen::Index>> LowerTiles(const Blocks& blocks) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> tiles;
  for (Eigen::Index j = 0; j < blocks.count; ++j)
    for (Eigen::Index i = j + 1; i < blocks.count; ++i) tiles.emplace_back(i, j);
  for (Eigen::Index i = 0; i < blocks.count; ++i) tiles.emplace_back(i, i);
  return tiles;
}

constexpr Eigen::Index kTile = 256;  // Gram tile side
constexpr Eigen::Index kDepth = 512;  // one pass: two 256 x 512 float panels, 1 MB (the L2 of a core)

// Centred B B^T in double (m x m), where B is the centred data Xc (N x P,
// Gram form, m = N) or Xc^T (covariance form, m = P). Each lower tile is one
// work item, computed by one thread with single-threaded Eigen: it walks the
// depth of the product (pixels, or images) in chunks of kDepth, centres its
// two panels of each chunk into its own small buffers and adds their float
// product in double, in chunk order. So every entry has the same arithmetic
// whatever the thread count, there is one barrier, and no centred copy of
// all the images is made (on these machines the first touch of 100 MB of
// fresh memory costs more than a tenth of the products).
Eigen::MatrixXd CentredGram(const Eigen::Ref<const RowMatrixXf>& x, const Eigen::VectorXf& mean, bool gram,
                            int threads) {
  const Eigen::Index m = gram ? x.rows() : x.cols(), depth = gram ? x.cols() : x.rows();
  const Blocks cut(m, kTile), depth_cut(depth, kDepth);
  const auto tiles = LowerTiles(cut);
  Eigen::MatrixXd out(m, m);
  // Each thread's panels and product, made once: fresh memory is slow here.
  struct Scratch {
    RowMatrixXf a, b;  // m-block x depth-chunk panels of B
    Eigen::MatrixXf product;
  };
  std::vector<Scratch> scratch(size_t(std::max(threads, 1)));
  ParallelFor(long(tiles.size()), threads, [&](long t) {
    SingleThreadedEigen single_threaded;
    const auto [bi, bj] = tiles[size_t(t)];
    const Eigen::Index i0 = cut.begin(bi), ti = cut.length(bi);
    const Eigen::Index j0 = cut.begin(bj), tj = cut.length(bj);
    Scratch& own = scratch[size_t(omp_get_thread_num())];
    RowMatrixXf& a = own.a;
    RowMatrixXf& b = own.b;
    Eigen::MatrixXf& product = own.product;
    a.resize(cut.step, depth_cut.step);  // no-ops after a thread's first tile
    b.resize(cut.step, depth_cut.step);
    product.resize(cut.step, cut.step);
    auto panel = [&](RowMatrixXf& dst, Eigen::Index r0, Eigen::Index rows, Eigen::Index d0, Eigen::Index k) {
      if (gram)  // images r0.., pixels d0..
        dst.topLeftCorner(rows, k) = x.block(r0, d0, rows, k).rowwise() - mean.segment(d0, k).transpose();
      else  // pixels r0.., images d0..
        dst.topLeftCorner(rows, k) =
            (x.block(d0, r0, k, rows).rowwise() - mean.segment(r0, rows).transpose()).transpose();
    };
    auto dst = out.block(i0, j0, ti, tj);
    for (Eigen::Index chunk = 0; chunk < depth_cut.count; ++chunk) {
      const Eigen::Index d0 = depth_cut.begin(chunk), k = depth_cut.length(chunk);
      panel(a, i0, ti, d0, k);
      auto p_ij = product.topLeftCorner(ti, tj);
      if (bi == bj) {
        p_ij.setZero();
        p_ij.selfadjointView<Eigen::Lower>().rankUpdate(a.topLeftCorner(ti, k));
      } else {
        panel(b, j0, tj, d0, k);
        p_ij.noalias() = a.topLeftCorner(ti, k) * b.topLeftCorner(tj, k).transpose();
      }
      for (Eigen::Index c = 0; c < tj; ++c) {
        const Eigen::Index from = bi == bj ? c : 0;  // diagonal tiles: lower part only
        if (chunk == 0)
          dst.col(c).tail(ti - from) = p_ij.col(c).tail(ti - from).cast<double>();
        else
          dst.col(c).tail(ti - from) += p_ij.col(c).tail(ti - from).cast<double>();
      }
    }
    // Mirror into the upper triangle.
    if (bi != bj) {
      out.block(j0, i0, tj, ti) = dst.transpose();
    } else {
      for (Eigen::Index c = 0; c < ti; ++c)
        for (Eigen::Index r = c + 1; r < ti; ++r) out(i0 + c, i0 + r) = out(i0 + r, i0 + c);
    }
  });
  return out;
}

// Gram form: basis rows u^T Xc (D x P, before normalisation), a block of
// pixels per work item. Eigenvectors of the centred Gram matrix are
// orthogonal to the vector of ones, so u^T Xc = u^T X - (u^T 1) m^T with
// u^T 1 ~ 0: the product needs no centred copy of the images, and the
// correction (kept, in double) is at the rounding level.
RowMatrixXd GramBasis(const Eigen::Ref<const RowMatrixXf>& x, const Eigen::VectorXf& mean,
                      const Eigen::MatrixXd& vectors, int threads) {
  constexpr Eigen::Index kPixels = 256;
  const Eigen::Index p = x.cols();
  const Blocks cut(p, kPixels);
  const Eigen::MatrixXf u = vectors.transpose().cast<float>();  // D x N
  const Eigen::VectorXd ones = u.cast<double>().rowwise().sum();
  RowMatrixXd basis(u.rows(), p);
  std::vector<Eigen::MatrixXf> parts(size_t(std::max(threads, 1)));
  ParallelFor(long(cut.count), threads, [&](long b) {
    SingleThreadedEigen single_threaded;
    const Eigen::Index c0 = cut.begin(b), cols = cut.length(b);
    Eigen::MatrixXf& part = parts[size_t(omp_get_thread_num())];
    part.resize(u.rows(), cut.step);  // a no-op after a thread's first block
    part.leftCols(cols).noalias() = u * x.middleCols(c0, cols);
    basis.middleCols(c0, cols) =
        part.leftCols(cols).cast<double>() - ones * mean.segment(c0, cols).cast<double>().transpose();
  });
  return basis;
}

}  // namespace

void Pca::Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) {
  CheckImages("PCA", images);
  const Eigen::Index n = images.rows(), p = images.cols();
  if (components_ < 1) Fail("PCA: number of components must be positive (got {})", components_);
  if (components_ > std::min(n, p))
    Fail("PCA: {} components requested but the {} images of {} pixels give at most {}", components_, n,
         p, std::min(n, p));
  // Work is shared among the caller's threads in fixed blocks, each computed
  // by one thread with single-threaded Eigen: the same bytes whatever the
  // thread count.
  const int threads = omp_get_max_threads();
  SingleThreadedEigen single_threaded;
  const bool gram = form_ == Form::kGram || (form_ == Form::kAuto && n <= p);
  // 8-bit images (what the renderer makes): the Gram from exact integer
  // products (features/integer_gram.h); other images: in float.
  std::vector<uint8_t> bytes;
  const bool integer = gram && p <= kMaxGramPixels && EightBitLevels(images, &bytes, threads);
  mean_ = integer ? ColumnMeansOfBytes(bytes.data(), int(n), int(p), threads) : ColumnMeans(images, threads);
  Eigen::MatrixXd g = integer ? CentredGramOfBytes(bytes.data(), int(n), int(p), mean_, threads, ActiveInt16Kernel())
                              : CentredGram(images, mean_, gram, threads);
  bytes = std::vector<uint8_t>();
  integer_gram_ = integer;
  const double total = g.trace();
  TopEigenOptions options = eigen_options_;
  options.threads = threads;
  TopEigen top = TopEigenpairs(g, components_, rng, options);
  if (!top.converged)
    Fail("PCA: the top {} eigenvectors of the {}x{} {} matrix did not converge in {} iterations "
         "(residual {:.3g}, tolerance {:.3g})",
         components_, g.rows(), g.rows(), gram ? "Gram" : "covariance", top.iterations, top.residual,
         eigen_options_.tolerance);
  g = Eigen::MatrixXd();  // free the m x m matrix before the basis is formed
  const Eigen::VectorXd values = top.values;
  // Gram eigenvectors u give basis rows u^T Xc / sqrt(lambda); covariance
  // eigenvectors are the basis.
  RowMatrixXd basis = gram ? GramBasis(images, mean_, top.vectors, threads) : RowMatrixXd(top.vectors.transpose());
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
