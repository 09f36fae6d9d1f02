#pragma once
// Input checks shared by the feature extractors.
#include <string>

#include "features/feature_extractor.h"

namespace grasptune {

// Throws Error naming `what` for empty or non-finite images.
void CheckImages(const std::string& what, const Eigen::Ref<const RowMatrixXf>& images);
// Whether every pixel is finite (blocks of rows on `threads`; 0: OpenMP's default).
bool AllFinite(const Eigen::Ref<const RowMatrixXf>& images, int threads = 0);
// Throws Error unless images have `pixels` columns and out is rows x dim.
void CheckTransformShapes(const std::string& what, const Eigen::Ref<const RowMatrixXf>& images,
                          const Eigen::Ref<RowMatrixXf>& out, int pixels, int dim);
// Column means in double (a float running sum over 3,000 images loses digits).
// Each column is summed in row order by one thread, so the bytes do not
// depend on `threads` (blocks of columns are shared among that many threads).
Eigen::VectorXf ColumnMeans(const Eigen::Ref<const RowMatrixXf>& images, int threads = 1);

}  // namespace grasptune
