#pragma once
// 8-bit images -> feature vectors, the hot path of estimation (about 90% of
// the work). For PCA the pixel scale 1/255 and the mean are folded into the
// basis, x = (B/255) p - B m, so a block of images is one float GEMM straight
// from the converted bytes; other extractors go through their Transform().
#include <cstdint>
#include <vector>

#include "bank/compiled_module.h"
#include "features/feature_extractor.h"

namespace grasptune {

class ImageProjector {
 public:
  ImageProjector() = default;
  explicit ImageProjector(const FeatureExtractor& fe);  // fe must outlive this
  int pixels() const { return pixels_; }
  int dims() const { return dims_; }
  // images: n * pixels bytes; features: n x dims row-major. `scratch` is
  // reused between calls (one per thread).
  void Project(const uint8_t* images, int n, float* features, std::vector<float>& scratch) const;

 private:
  const FeatureExtractor* fe_ = nullptr;
  int pixels_ = 0, dims_ = 0;
  bool folded_ = false;
  RowMatrixF basis_t_;           // P x D: B^T / 255
  Eigen::RowVectorXf offset_;    // D: B m
};

}  // namespace grasptune
