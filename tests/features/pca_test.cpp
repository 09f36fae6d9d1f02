#include "features/pca.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "features/image_checks.h"
#include "features/top_eigen.h"
#include "synthetic_images.h"
#include "util/error.h"
#include "util/linalg.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

// Reference PCA: every eigenpair of the larger of the centred data's Gram
// matrix X X' and covariance X'X, in double, with the dense solver rather
// than the subspace iteration. A default fit (and the thread-count tests'
// forced forms) decomposes the smaller, so the reference takes the other
// route; where a test fits both forms, it shares one form's matrix but not
// its precision (double data instead of float or integer products). From
// the Gram matrix the basis is X'u / sqrt(lambda).
Eigen::MatrixXd ReferenceBasis(const RowMatrixXf& x, int d, Eigen::VectorXd* evr) {
  Eigen::MatrixXd xd = x.cast<double>();
  xd.rowwise() -= xd.colwise().mean();
  const bool gram = xd.rows() > xd.cols();
  const SymmetricEigen e = SymmetricEigenpairs(gram ? Eigen::MatrixXd(xd * xd.transpose())
                                                    : Eigen::MatrixXd(xd.transpose() * xd));
  EXPECT_TRUE(e.converged);
  const Eigen::VectorXd lambda = e.values.reverse().cwiseMax(0.0);
  *evr = lambda.head(d) / lambda.sum();
  Eigen::MatrixXd v = e.vectors.rightCols(d).rowwise().reverse();
  if (gram) {
    v = xd.transpose() * v;
    v.colwise().normalize();
  }
  return v.transpose();
}

void ExpectMatchesReference(const RowMatrixXf& x, int d, bool integer_gram = false) {
  Pca pca(d);
  std::mt19937_64 rng(1);
  pca.Fit(x, rng);
  EXPECT_EQ(pca.used_integer_gram(), integer_gram);
  Eigen::VectorXd evr;
  Eigen::MatrixXd ref = ReferenceBasis(x, d, &evr);
  Eigen::MatrixXd basis = pca.basis().cast<double>();
  // Orthonormal rows, the same directions (up to sign), the same ratios.
  EXPECT_LT((basis * basis.transpose() - Eigen::MatrixXd::Identity(d, d)).lpNorm<Eigen::Infinity>(), 1e-5);
  for (int k = 0; k < d; ++k) EXPECT_GT(std::abs(basis.row(k).dot(ref.row(k))), 1 - 1e-4) << "component " << k;
  EXPECT_LT((pca.explained_variance_ratio() - evr).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST(Pca, MatchesSvdWithFewImages) {  // N < P: Gram matrix path
  ExpectMatchesReference(testing::LowRankImages(60, 300, 6, 0.05, 1), 5);
}

TEST(Pca, MatchesSvdWithFewEightBitImages) {  // N < P, 8-bit: the integer Gram matrix
  ExpectMatchesReference(testing::EightBit(testing::LowRankImages(60, 300, 6, 0.05, 1)), 5, true);
}

TEST(Pca, MatchesSvdWithManyImages) {  // N > P: covariance path
  ExpectMatchesReference(testing::LowRankImages(500, 40, 6, 0.05, 2), 5);
}

TEST(Pca, TransformAndReconstructAreConsistent) {
  RowMatrixXf x = testing::LowRankImages(80, 200, 4, 0.0, 3);
  Pca pca(4);
  std::mt19937_64 rng(1);
  pca.Fit(x, rng);
  RowMatrixXf f = pca.Transform(x);
  // Rank-4 data with 4 components is reconstructed exactly.
  EXPECT_LT((pca.Reconstruct(f) - x).cwiseAbs().maxCoeff(), 1e-4);
  // Features are centred projections.
  Eigen::MatrixXd expected = (x.cast<double>().rowwise() - pca.mean().transpose().cast<double>()) *
                             pca.basis().cast<double>().transpose();
  EXPECT_LT((f.cast<double>() - expected).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Pca, SubspaceIterationMatchesTheFullSolver) {
  std::mt19937_64 rng(5);
  const int m = 300, d = 8;
  Eigen::MatrixXd a(m, m);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = Normal(rng);
  const Eigen::MatrixXd q = OrthonormalColumns(a);
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = std::pow(0.9, i);
  Eigen::MatrixXd s = q * lambda.asDiagonal() * q.transpose();
  TopEigenOptions o;
  o.full_decomposition_limit = 10;  // force the iterative path
  // Float products first (the default), or double throughout: the same
  // accuracy, as the last iterations are in double either way. A float_until
  // below float's rounding floor: the float phase ends when the residual
  // stops falling, not after max_iterations.
  int iterations_double = 0;
  for (double float_until : {0.0, 1e-5, 1e-14}) {
    o.float_until = float_until;
    TopEigen it = TopEigenpairs(s, d, rng, o);
    EXPECT_GT(it.iterations, 0);
    EXPECT_TRUE(it.converged) << float_until;
    if (float_until == 0) iterations_double = it.iterations;
    EXPECT_LE(it.iterations, iterations_double + 5) << float_until;
    for (int k = 0; k < d; ++k) {
      EXPECT_NEAR(it.values[k], lambda[k], 1e-9) << float_until;
      EXPECT_GT(std::abs(it.vectors.col(k).dot(q.col(k))), 1 - 1e-7) << float_until;
    }
  }
  o.float_until = -1;
  EXPECT_THROW(TopEigenpairs(s, d, rng, o), Error);
}

// A symmetric matrix whose eigenvalues after the first few are tightly
// clustered: subspace iteration separates them only slowly.
Eigen::MatrixXd ClusteredSpectrum(int m, std::mt19937_64& rng) {
  Eigen::MatrixXd a(m, m);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = Normal(rng);
  const Eigen::MatrixXd q = OrthonormalColumns(a);
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = 1.0 - 1e-3 * i / m;
  return q * lambda.asDiagonal() * q.transpose();
}

TEST(Pca, SubspaceIterationReportsNonConvergence) {
  std::mt19937_64 rng(7);
  Eigen::MatrixXd s = ClusteredSpectrum(200, rng);
  TopEigenOptions o;
  o.full_decomposition_limit = 10;
  o.max_iterations = 3;
  TopEigen it = TopEigenpairs(s, 5, rng, o);
  EXPECT_FALSE(it.converged);
  EXPECT_EQ(it.iterations, 3);
  EXPECT_GT(it.residual, o.tolerance);
  // A well separated spectrum converges and says so.
  o.max_iterations = 300;
  Eigen::VectorXd lambda(200);
  for (int i = 0; i < 200; ++i) lambda[i] = std::pow(0.5, i);
  Eigen::MatrixXd a(200, 200);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = Normal(rng);
  const Eigen::MatrixXd q = OrthonormalColumns(a);
  TopEigen good = TopEigenpairs(q * lambda.asDiagonal() * q.transpose(), 5, rng, o);
  EXPECT_TRUE(good.converged);
  EXPECT_LE(good.residual, o.tolerance);
  o.max_iterations = 0;
  EXPECT_THROW(TopEigenpairs(s, 5, rng, o), Error);
}

TEST(Pca, FitFailsWhenTheEigenvectorsDoNotConverge) {
  // White noise: the covariance spectrum is flat, so 3 iterations are far
  // from enough; Fit must say so instead of returning a rough basis.
  std::mt19937_64 noise(3);
  RowMatrixXf x(400, 60);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = float(0.5 + 0.1 * Normal(noise));
  Pca pca(5);
  TopEigenOptions o;
  o.full_decomposition_limit = 10;
  o.max_iterations = 3;
  pca.set_eigen_options(o);
  std::mt19937_64 rng(1);
  try {
    pca.Fit(x, rng);
    FAIL() << "no error for an unconverged eigen-decomposition";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

TEST(Pca, GramAndCovarianceFormsAgree) {
  // The same images through both matrices (N x N and P x P) give the same
  // basis and ratios, each matching the reference; for N < P and N > P.
  for (auto [n, p] : {std::pair{60, 90}, std::pair{150, 70}}) {
    RowMatrixXf x = testing::LowRankImages(n, p, 6, 0.05, 11);
    Eigen::VectorXd evr_ref;
    Eigen::MatrixXd ref = ReferenceBasis(x, 5, &evr_ref);
    Pca a(5), b(5);
    a.set_form(Pca::Form::kGram);
    b.set_form(Pca::Form::kCovariance);
    std::mt19937_64 ra(1), rb(1);
    a.Fit(x, ra);
    b.Fit(x, rb);
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd ak = a.basis().row(k).transpose().cast<double>();
      const Eigen::VectorXd bk = b.basis().row(k).transpose().cast<double>();
      EXPECT_GT(std::abs(ak.dot(bk)), 1 - 1e-5) << n << "x" << p << " component " << k;
      EXPECT_GT(std::abs(ak.dot(ref.row(k).transpose())), 1 - 1e-5) << n << "x" << p << " component " << k;
    }
    EXPECT_LT((a.explained_variance_ratio() - evr_ref).lpNorm<Eigen::Infinity>(), 1e-5);
    EXPECT_LT((b.explained_variance_ratio() - evr_ref).lpNorm<Eigen::Infinity>(), 1e-5);
  }
}

TEST(Pca, SameBytesWhateverTheThreadCount) {
  // Large enough that Eigen would split the products across threads if Fit
  // let it, and a 1,100-row Gram matrix: past the dense limit, so the
  // subspace iteration runs too.
  RowMatrixXf x = testing::LowRankImages(1100, 1200, 8, 0.05, 12);
  Pca one(6), two(6);
  std::mt19937_64 r1(1), r2(1);
  const test_support::ScopedThreadCount threads(1);
  one.Fit(x, r1);
  const RowMatrixXf f1 = one.Transform(x);
  threads.Set(2);
  two.Fit(x, r2);
  const RowMatrixXf f2 = two.Transform(x);
  EXPECT_EQ(one.basis(), two.basis());
  EXPECT_EQ(one.mean(), two.mean());
  EXPECT_EQ(f1, f2);
}

// Fits with 1, 2 and 3 threads and expects the same bytes. The sizes cut the
// matrix into several 256-row tiles, its depth into several 512-long chunks,
// the basis into several 256-pixel column blocks and S into several 128-row
// blocks, and the subspace iteration is forced, so each of those loops is
// really shared among the threads.
void ExpectSameBytesForThreadCounts(int n, int p, Pca::Form form, bool eight_bit = false) {
  RowMatrixXf x = testing::LowRankImages(n, p, 12, 0.05, 21);
  if (eight_bit) x = testing::EightBit(x);
  TopEigenOptions o;
  o.full_decomposition_limit = 50;
  std::vector<std::unique_ptr<Pca>> fits;
  {
    const test_support::ScopedThreadCount count(1);
    for (int threads : {1, 2, 3}) {
      auto pca = std::make_unique<Pca>(10);
      pca->set_form(form);
      pca->set_eigen_options(o);
      std::mt19937_64 rng(1);
      count.Set(threads);
      pca->Fit(x, rng);
      fits.push_back(std::move(pca));
    }
  }
  // The fit itself is right, not merely repeatable.
  Eigen::VectorXd evr;
  const Eigen::MatrixXd ref = ReferenceBasis(x, 10, &evr);
  for (int k = 0; k < 10; ++k)
    EXPECT_GT(std::abs(fits[0]->basis().row(k).cast<double>().dot(ref.row(k))), 1 - 1e-4) << "component " << k;
  EXPECT_LT((fits[0]->explained_variance_ratio() - evr).lpNorm<Eigen::Infinity>(), 1e-5);
  for (size_t t = 1; t < fits.size(); ++t) {
    EXPECT_EQ(fits[t]->mean(), fits[0]->mean()) << t + 1 << " threads";
    EXPECT_EQ(fits[t]->basis(), fits[0]->basis()) << t + 1 << " threads";
    EXPECT_EQ(fits[t]->explained_variance_ratio(), fits[0]->explained_variance_ratio()) << t + 1 << " threads";
  }
}

TEST(Pca, GramFitIsTheSameBytesWithOneTwoAndThreeThreads) {
  ExpectSameBytesForThreadCounts(600, 1100, Pca::Form::kGram);
}

TEST(Pca, EightBitGramFitIsTheSameBytesWithOneTwoAndThreeThreads) {
  ExpectSameBytesForThreadCounts(600, 1100, Pca::Form::kGram, true);
}

TEST(Pca, CovarianceFitIsTheSameBytesWithOneTwoAndThreeThreads) {
  ExpectSameBytesForThreadCounts(1100, 600, Pca::Form::kCovariance);
}

TEST(Pca, SaveLoadRoundTrip) {
  RowMatrixXf x = testing::LowRankImages(50, 100, 5, 0.05, 4);
  Pca pca(3);
  std::mt19937_64 rng(1);
  pca.Fit(x, rng);
  ArchiveWriter w("features");
  SaveFeatureExtractor(pca, w);
  const std::string bytes = w.Bytes();
  ArchiveReader r(bytes, "features", "mem");
  auto back = LoadFeatureExtractor(r);
  ASSERT_EQ(back->name(), "pca");
  EXPECT_EQ(back->output_dim(), 3);
  EXPECT_EQ(back->Transform(x), pca.Transform(x));
  EXPECT_EQ(dynamic_cast<Pca&>(*back).basis(), pca.basis());
  std::string corrupt = bytes;
  corrupt[bytes.size() / 3] ^= 8;
  EXPECT_THROW({ ArchiveReader c(corrupt, "features", "mem"); LoadFeatureExtractor(c); }, Error);
  EXPECT_THROW({ ArchiveReader c(bytes.substr(0, bytes.size() / 2), "features", "mem"); LoadFeatureExtractor(c); }, Error);
}

TEST(Pca, BadInputIsAnError) {
  std::mt19937_64 rng(1);
  Pca pca(5);
  EXPECT_THROW(pca.Fit(RowMatrixXf(0, 10), rng), Error);
  EXPECT_THROW(pca.Fit(RowMatrixXf::Zero(4, 10), rng), Error);  // D > N
  EXPECT_THROW(pca.Fit(RowMatrixXf::Zero(10, 4), rng), Error);  // D > P
  RowMatrixXf bad = RowMatrixXf::Zero(10, 10);
  bad(2, 3) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(pca.Fit(bad, rng), Error);
  EXPECT_THROW(pca.Transform(RowMatrixXf::Zero(2, 10)), Error);  // not fitted
  pca.Fit(testing::LowRankImages(20, 10, 3, 0.1, 1), rng);
  EXPECT_THROW(pca.Transform(RowMatrixXf::Zero(2, 11)), Error);
  EXPECT_THROW(pca.Reconstruct(RowMatrixXf::Zero(2, 4)), Error);
}

TEST(ImageChecks, AllFiniteFindsEveryKindOfNonFiniteAnywhere) {
  // Blocks of rows on threads: a bad pixel in any block, at any column.
  RowMatrixXf x = RowMatrixXf::Constant(150, 37, 0.5f);
  x(0, 0) = std::numeric_limits<float>::max();
  x(1, 1) = -std::numeric_limits<float>::max();
  x(2, 2) = std::numeric_limits<float>::denorm_min();
  x(3, 3) = -0.0f;
  for (int threads : {1, 2, 3}) EXPECT_TRUE(AllFinite(x, threads)) << threads;
  for (float v : {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()})
    for (auto [r, c] : {std::pair{0, 0}, std::pair{63, 36}, std::pair{64, 0}, std::pair{149, 36}}) {
      RowMatrixXf y = x;
      y(r, c) = v;
      for (int threads : {1, 2}) EXPECT_FALSE(AllFinite(y, threads)) << v << " at " << r << "," << c;
    }
  EXPECT_TRUE(AllFinite(RowMatrixXf(0, 5)));
}

TEST(Pca, ZeroVarianceComponentsStayOrthonormal) {
  RowMatrixXf x = testing::LowRankImages(30, 50, 2, 0.0, 6);  // rank 2, ask for 6
  Pca pca(6);
  std::mt19937_64 rng(1);
  pca.Fit(x, rng);
  Eigen::MatrixXd b = pca.basis().cast<double>();
  EXPECT_LT((b * b.transpose() - Eigen::MatrixXd::Identity(6, 6)).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_NEAR(pca.explained_variance_ratio().head(2).sum(), 1.0, 1e-5);
}

}  // namespace
}  // namespace grasptune
