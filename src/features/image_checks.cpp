#include "features/image_checks.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {

void CheckImages(const std::string& what, const Eigen::Ref<const RowMatrixXf>& images) {
  if (images.rows() == 0 || images.cols() == 0)
    Fail("{}: no images to fit ({} x {})", what, images.rows(), images.cols());
  if (!AllFinite(images)) Fail("{}: images contain non-finite pixel values", what);
}

bool AllFinite(const Eigen::Ref<const RowMatrixXf>& images, int threads) {
  // Eigen's allFinite() is a scalar loop here (44 ms for 2,000 images of
  // 13,230 pixels). A float is finite unless its exponent bits are all ones:
  // an integer test that vectorises, over fixed row blocks on the threads.
  constexpr Eigen::Index kRows = 64;
  const Eigen::Index n = images.rows(), p = images.cols();
  const long blocks = long((n + kRows - 1) / kRows);
  std::vector<uint8_t> bad(size_t(blocks), 0);
  ParallelFor(blocks, threads, [&](long b) {
    uint32_t any = 0;
    for (Eigen::Index r = b * kRows; r < std::min(n, (b + 1) * kRows); ++r) {
      const float* row = images.row(r).data();
      for (Eigen::Index c = 0; c < p; ++c) {
        uint32_t bits;
        std::memcpy(&bits, row + c, sizeof bits);
        any |= uint32_t((bits & 0x7f800000u) == 0x7f800000u);
      }
    }
    bad[size_t(b)] = uint8_t(any);
  });
  return std::find(bad.begin(), bad.end(), uint8_t(1)) == bad.end();
}

void CheckTransformShapes(const std::string& what, const Eigen::Ref<const RowMatrixXf>& images,
                          const Eigen::Ref<RowMatrixXf>& out, int pixels, int dim) {
  if (pixels == 0) Fail("{}: the extractor is not fitted", what);
  if (images.cols() != pixels)
    Fail("{}: images have {} pixels, the extractor was fitted on {}", what, images.cols(), pixels);
  if (out.rows() != images.rows() || out.cols() != dim)
    Fail("{}: output is {} x {}, expected {} x {}", what, out.rows(), out.cols(), images.rows(), dim);
}

Eigen::VectorXf ColumnMeans(const Eigen::Ref<const RowMatrixXf>& images, int threads) {
  constexpr Eigen::Index kColumns = 1024;  // 8 KB of double sums: stays in L1
  const Eigen::Index p = images.cols();
  Eigen::VectorXf mean(p);
  ParallelFor((p + kColumns - 1) / kColumns, threads, [&](long block) {
    const Eigen::Index c0 = block * kColumns, cols = std::min(kColumns, p - c0);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(cols);
    for (Eigen::Index r = 0; r < images.rows(); ++r)
      sum += images.row(r).segment(c0, cols).transpose().cast<double>();
    mean.segment(c0, cols) = (sum / double(images.rows())).cast<float>();
  });
  return mean;
}

}  // namespace grasptune
