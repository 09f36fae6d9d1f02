#pragma once
// The centred Gram matrix of 8-bit images, from exact integer products.
// S_ij = sum_p x_ip x_jp of the pixel bytes is an integer below 2^31 (up to
// kMaxGramPixels pixels), summed by the int16 projection kernels
// (features/projection_kernel.h): images in blocks of 30 play the basis and
// every later image plays the image, so only the lower triangle is computed.
// Integer sums are exact, so the matrix is the same to the byte whatever the
// kernel, the blocking or the thread count; and on AVX2 a vpmaddwd does 16
// products where a float FMA does 8. The centring is applied after, in
// double: G_ij = (S_ij - (r_i + r_j) + s) / 255^2 with r_i = sum_p x_ip m_p
// and s = sum_p m_p^2 (m in byte units): the float Gram of centred pixels
// keeps about 7 significant digits, this about 14.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "features/feature_extractor.h"
#include "features/projection_kernel_choice.h"

namespace grasptune {

inline constexpr int kMaxGramPixels = 33025;  // 255^2 * pixels < 2^31

// Whether every pixel is an 8-bit level k / 255 (k = 0..255, as k * (1 / 255)
// or k / 255 in float, the two ways images are made from bytes); if so the
// bytes k are written to *bytes (n x pixels). Row blocks on `threads`.
bool EightBitLevels(const Eigen::Ref<const RowMatrixXf>& images, std::vector<uint8_t>* bytes, int threads);

// Column means of n x pixels bytes in the scale of byte / 255, from exact
// integer column sums (the same bytes whatever `threads`).
Eigen::VectorXf ColumnMeansOfBytes(const uint8_t* images, int n, int pixels, int threads);

// images: n x pixels bytes; mean: pixels, in the scale of byte / 255.
// Returns G (n x n) for the pixels byte / 255 centred by mean.
Eigen::MatrixXd CentredGramOfBytes(const uint8_t* images, int n, int pixels, const Eigen::VectorXf& mean,
                                   int threads, Int16Kernel kernel);

}  // namespace grasptune
