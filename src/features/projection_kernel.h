#pragma once
// The PCA projection x = B (p / 255 - m) of 8-bit images in integers: the
// basis is quantised to int16 with one scale per component, the pixels are
// widened to int16 and multiplied into int32 accumulators by one of several
// kernels chosen at run time (features/projection_kernel_choice.h: AVX2's
// vpmaddwd, AVX512-VNNI's vpdpwssd, ..., or portable C++). Integer sums are
// exact, so an image's features do not depend on how images are blocked,
// batched or threaded, nor on the kernel or the CPU.
//
// Pixels are centred, p - 128, and the centring is folded into the offset;
// the kernels sum w p modulo 2^32 and 128 sum w is subtracted after.
// The scale of component d is the largest for which no int32 accumulator can
// overflow: every partial sum is bounded by 128 * sum_i |q_d,i|, and that
// bound is held below 2^31 (and |q_d,i| below 2^15). With a 13,230-pixel
// basis this keeps about 13 significant bits per weight; the feature error is
// a few 1e-5 of the feature norm (tests/bank/projection_test.cpp bounds it).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "features/projection_kernel_choice.h"
#include "features/projection_kernel_isa.h"

namespace grasptune {

// Components are packed in groups that one micro-kernel pass keeps in
// registers (kGroup components x up to 4 images of accumulators).
inline constexpr int kProjectionGroup = int16::kGroup;
inline constexpr int kProjectionChunk = int16::kChunk;  // int16 lanes of one zmm

struct QuantizedBasis {
  int pixels = 0, dims = 0;
  int chunks = 0;  // ceil(pixels / 32); the last chunk's padding weights are 0
  int groups = 0;  // ceil(dims / kProjectionGroup); padding components are 0
  // groups x chunks x kProjectionGroup x 32 weights: one group's weights for
  // one chunk of pixels are contiguous, so a pass streams them in order.
  std::vector<int16_t> packed;
  std::vector<double> dequant;  // dims: 1 / (255 * scale_d)
  std::vector<double> offset;   // dims: (B m)_d - 128 sum_i q_d,i * dequant_d
  std::vector<int64_t> bound;   // dims: 128 * sum_i |q_d,i|, < 2^31
  std::vector<int32_t> centring;  // dims: 128 * sum_i q_d,i (|.| <= bound)
};

// basis: D x P (rows are components), mean: P, in the 0..1 pixel scale.
QuantizedBasis QuantizeBasis(const Eigen::Ref<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic,
                                                                  Eigen::RowMajor>>& basis,
                             const Eigen::Ref<const Eigen::VectorXf>& mean);

// images: n * pixels bytes, contiguous; features: n x dims row-major. With
// this process's kernel (ActiveInt16Kernel()) or a given one, which must be
// supported; the bytes are the same either way.
void ProjectQuantized(const QuantizedBasis& q, const uint8_t* images, int n, float* features);
void ProjectQuantized(const QuantizedBasis& q, const uint8_t* images, int n, float* features, Int16Kernel kernel);

// The kernels' raw sums (features/projection_kernel_isa.h) with a given,
// supported kernel: for each of n images and each packed component e,
// sums[i * groups * kProjectionGroup + e] = sum_j w_e,j p_i,j modulo 2^32.
void Int16Sums(const int16::PackedBasis& basis, const uint8_t* images, int n, int32_t* sums, Int16Kernel kernel);

}  // namespace grasptune
