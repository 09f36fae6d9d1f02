#pragma once
// 8-bit images -> feature vectors, the hot path of estimation (about 90% of
// the work). For PCA the pixel scale 1/255 and the mean are folded into the
// basis, x = (B/255) p - B m. By default that is an exact int16 x int16
// integer product of a quantised basis (features/projection_kernel.h), with the
// fastest kernel the CPU has and the same bytes on every CPU; on request, one
// float product per image straight from the converted bytes. Other
// extractors go through their Transform(). Either way an image's features
// depend only on that image: the same bytes batched, alone, on any thread.
#include <cstdint>
#include <string>
#include <vector>

#include "bank/compiled_module.h"
#include "features/projection_kernel.h"
#include "features/feature_extractor.h"

namespace grasptune {

enum class ProjectionKernel {
  kAuto,     // the integer projection (the same bytes on every CPU)
  kFloat,    // plain float products (Eigen's, so they depend on the build's vector width)
  kInteger,  // quantised int16 basis, with the kernel of ActiveInt16Kernel()
};
std::string ProjectionKernelToString(ProjectionKernel k);

class ImageProjector {
 public:
  ImageProjector() = default;
  // fe must outlive this.
  explicit ImageProjector(const FeatureExtractor& fe, ProjectionKernel kernel = ProjectionKernel::kAuto);
  int pixels() const { return pixels_; }
  int dims() const { return dims_; }
  // The kernel actually used (kFloat or kInteger); kFloat for non-PCA extractors.
  ProjectionKernel kernel() const { return kernel_; }
  // The int16 kernel when kernel() is kInteger, decided at construction (so
  // that a bad GRASPTUNE_KERNEL fails here, not inside a parallel loop).
  Int16Kernel int16_kernel() const { return int16_kernel_; }
  // images: n * pixels bytes; features: n x dims row-major. `scratch` is
  // reused between calls (one per thread).
  void Project(const uint8_t* images, int n, float* features, std::vector<float>& scratch) const;

 private:
  const FeatureExtractor* fe_ = nullptr;
  int pixels_ = 0, dims_ = 0;
  bool folded_ = false;
  ProjectionKernel kernel_ = ProjectionKernel::kFloat;
  Int16Kernel int16_kernel_ = Int16Kernel::kReference;
  RowMatrixF basis_t_;           // P x D: B^T / 255
  Eigen::RowVectorXf offset_;    // D: B m
  QuantizedBasis quantized_;     // when kernel_ == kInteger
};

}  // namespace grasptune
