#include "bank/image_projector.h"

#include "features/pca.h"

namespace grasptune {

std::string ProjectionKernelToString(ProjectionKernel k) {
  switch (k) {
    case ProjectionKernel::kAuto: return "auto";
    case ProjectionKernel::kFloat: return "float";
    case ProjectionKernel::kInteger: return "int16";
  }
  return "unknown";
}

ImageProjector::ImageProjector(const FeatureExtractor& fe, ProjectionKernel kernel)
    : fe_(&fe), pixels_(fe.input_dim()), dims_(fe.output_dim()) {
  if (const auto* pca = dynamic_cast<const Pca*>(&fe)) {
    folded_ = true;
    basis_t_ = (pca->basis().transpose() / 255.0f);
    offset_ = (pca->basis() * pca->mean()).transpose();
    if (kernel != ProjectionKernel::kFloat) {
      kernel_ = ProjectionKernel::kInteger;
      int16_kernel_ = ActiveInt16Kernel();
      quantized_ = QuantizeBasis(pca->basis(), pca->mean());
    }
  }
}

void ImageProjector::Project(const uint8_t* images, int n, float* features, std::vector<float>& scratch) const {
  if (kernel_ == ProjectionKernel::kInteger) {
    ProjectQuantized(quantized_, images, n, features, int16_kernel_);
    return;
  }
  const size_t count = size_t(n) * pixels_;
  if (scratch.size() < count) scratch.resize(count);
  if (folded_) {
    for (size_t i = 0; i < count; ++i) scratch[i] = images[i];
  } else {
    for (size_t i = 0; i < count; ++i) scratch[i] = images[i] * (1.0f / 255.0f);
  }
  Eigen::Map<const RowMatrixF> p(scratch.data(), n, pixels_);
  Eigen::Map<RowMatrixF> x(features, n, dims_);
  if (folded_) {
    // One product per image, not one GEMM per block: a GEMM's summation order
    // depends on the block's size, and an image must not depend on its batch.
    for (int i = 0; i < n; ++i) x.row(i).noalias() = p.row(i) * basis_t_;
    x.rowwise() -= offset_;
  } else {
    fe_->Transform(p, x);
  }
}

}  // namespace grasptune
