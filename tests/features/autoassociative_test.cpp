#include "features/autoassociative.h"

#include <gtest/gtest.h>

#include "features/pca.h"
#include "synthetic_images.h"
#include "util/error.h"

namespace grasptune {
namespace {

double MeanSquaredReconstruction(const RowMatrixXf& x, const RowMatrixXf& rec) {
  return (x - rec).cast<double>().squaredNorm() / double(x.rows());
}

TEST(Autoassociative, GradientMatchesFiniteDifferences) {
  RowMatrixXf x = testing::LowRankImages(20, 12, 3, 0.1, 1);
  Eigen::VectorXf mean = x.colwise().mean().transpose();
  AutoassociativeLoss loss(x, mean, 3);
  std::mt19937_64 rng(2);
  Eigen::VectorXd w(loss.num_parameters());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = 0.3 * Normal(rng);
  GradientCheckResult r = CheckGradient(loss, w);
  EXPECT_TRUE(r.ok) << r.max_rel_error << " at " << r.worst_index;
}

TEST(Autoassociative, ReachesThePcaSubspace) {
  // 400 training and 200 held-out images of 20 x 20 pixels, rank 8 + noise, D = 5.
  RowMatrixXf all = testing::LowRankImages(600, 400, 8, 0.05, 3);
  RowMatrixXf train = all.topRows(400), test = all.bottomRows(200);
  std::mt19937_64 rng(4);
  Pca pca(5);
  pca.Fit(train, rng);
  Autoassociative net(5);
  net.Fit(train, rng);
  const double angle = testing::LargestPrincipalAngleDeg(pca.basis().cast<double>(),
                                                         net.decoder().transpose().cast<double>());
  EXPECT_LT(angle, 5.0) << net.summary().BriefReport();
  const double pca_err = MeanSquaredReconstruction(test, pca.Reconstruct(pca.Transform(test)));
  const double net_err = MeanSquaredReconstruction(test, net.Reconstruct(net.Transform(test)));
  EXPECT_LT(net_err, 1.02 * pca_err) << "PCA " << pca_err << " network " << net_err;
}

TEST(Autoassociative, SaveLoadRoundTripAndErrors) {
  RowMatrixXf x = testing::LowRankImages(40, 30, 3, 0.05, 5);
  AutoassociativeOptions o;
  o.optimizer_options.max_iterations = 30;
  Autoassociative net(3, o);
  std::mt19937_64 rng(1);
  net.Fit(x, rng);
  ArchiveWriter w("features");
  SaveFeatureExtractor(net, w);
  const std::string bytes = w.Bytes();
  ArchiveReader r(bytes, "features", "mem");
  auto back = LoadFeatureExtractor(r);
  ASSERT_EQ(back->name(), "autoassociative");
  EXPECT_EQ(back->Transform(x), net.Transform(x));
  EXPECT_EQ(dynamic_cast<Autoassociative&>(*back).decoder(), net.decoder());
  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 2;
  EXPECT_THROW({ ArchiveReader c(corrupt, "features", "mem"); LoadFeatureExtractor(c); }, Error);
  EXPECT_THROW(net.Fit(RowMatrixXf(0, 30), rng), Error);
  EXPECT_THROW(Autoassociative(50).Fit(x, rng), Error);  // D > P
  EXPECT_THROW(net.Transform(RowMatrixXf::Zero(1, 29)), Error);
}

TEST(Autoassociative, SameSeedSameBytes) {
  RowMatrixXf x = testing::LowRankImages(40, 30, 3, 0.05, 6);
  AutoassociativeOptions o;
  o.optimizer_options.max_iterations = 20;
  Autoassociative a(3, o), b(3, o);
  std::mt19937_64 ra(9), rb(9);
  a.Fit(x, ra);
  b.Fit(x, rb);
  EXPECT_EQ(a.encoder(), b.encoder());
  EXPECT_EQ(a.decoder(), b.decoder());
}

}  // namespace
}  // namespace grasptune
