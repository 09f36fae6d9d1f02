#include "features/image_checks.h"

#include <algorithm>

#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {

void CheckImages(const std::string& what, const Eigen::Ref<const RowMatrixXf>& images) {
  if (images.rows() == 0 || images.cols() == 0)
    Fail("{}: no images to fit ({} x {})", what, images.rows(), images.cols());
  if (!images.allFinite()) Fail("{}: images contain non-finite pixel values", what);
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
