#include "features/image_checks.h"

#include "util/error.h"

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

Eigen::VectorXf ColumnMeans(const Eigen::Ref<const RowMatrixXf>& images) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(images.cols());
  for (Eigen::Index r = 0; r < images.rows(); ++r) sum += images.row(r).transpose().cast<double>();
  return (sum / double(images.rows())).cast<float>();
}

}  // namespace grasptune
