// Eigen's matrix products give the same bytes whatever OpenMP's thread
// count and whatever CPU: the build runs every product on its caller's
// thread and blocks it for fixed cache sizes (CMakeLists.txt). Without that,
// a product large enough for Eigen to split among threads is blocked
// differently with two threads than with one, and the blocking follows the
// cache sizes CPUID reports.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Core>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace grasptune {
namespace eigen_products_test {

Eigen::MatrixXd Random(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = double(rng() >> 11) * 0x1.0p-53 - 0.5;
  return m;
}

TEST(EigenProducts, CacheSizesAreTheBuildsNotTheCpus) {
  EXPECT_EQ(Eigen::l1CacheSize(), 32768);
  EXPECT_EQ(Eigen::l2CacheSize(), 1048576);
  EXPECT_EQ(Eigen::l3CacheSize(), 33554432);
  EXPECT_EQ(Eigen::nbThreads(), 1);
}

TEST(EigenProducts, SameBytesWhateverOpenMpsThreadCount) {
  const Eigen::MatrixXd a = Random(600, 2000, 1), b = Random(2000, 400, 2);
#ifdef _OPENMP
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  const Eigen::MatrixXd one = a * b;
#ifdef _OPENMP
  omp_set_num_threads(4);
#endif
  const Eigen::MatrixXd four = a * b;
#ifdef _OPENMP
  omp_set_num_threads(before);
#endif
  EXPECT_EQ(one, four);  // every element, bit for bit
}

}  // namespace eigen_products_test
}  // namespace grasptune
