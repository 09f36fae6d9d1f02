#include "bank/projection_kernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/error.h"

#if defined(__AVX512VNNI__) && defined(__AVX512BW__)
#include <immintrin.h>
#define GT_HAVE_VNNI 1
#else
#define GT_HAVE_VNNI 0
#endif

namespace grasptune {

namespace {
// Pixels enter the kernel centred, p - 128 in [-128, 127]: half the range of
// p, so twice the scale fits under the overflow bound.
constexpr int64_t kPixelCentre = 128, kPixelMax = 128;
}  // namespace

QuantizedBasis QuantizeBasis(const Eigen::Ref<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic,
                                                                  Eigen::RowMajor>>& basis,
                             const Eigen::Ref<const Eigen::VectorXf>& mean) {
  GT_CHECK(basis.cols() == mean.size());
  QuantizedBasis q;
  q.pixels = int(basis.cols());
  q.dims = int(basis.rows());
  q.chunks = (q.pixels + kProjectionChunk - 1) / kProjectionChunk;
  q.groups = (q.dims + kProjectionGroup - 1) / kProjectionGroup;
  q.packed.assign(size_t(q.groups) * q.chunks * kProjectionGroup * kProjectionChunk, 0);
  q.dequant.assign(q.dims, 0.0);
  q.offset.assign(q.dims, 0.0);
  q.bound.assign(q.dims, 0);
  constexpr double kMaxSum = double(std::numeric_limits<int32_t>::max());
  for (int d = 0; d < q.dims; ++d) {
    const auto row = basis.row(d).cast<double>();
    q.offset[d] = row.dot(mean.cast<double>());
    const double abs_sum = row.cwiseAbs().sum(), abs_max = row.cwiseAbs().maxCoeff();
    if (!(abs_max > 0) || !std::isfinite(abs_sum)) continue;  // a zero component projects to 0 - offset
    // Rounding adds at most 0.5 per weight to the sum, hence the margin.
    double scale = std::min(32767.0 / abs_max, (kMaxSum / kPixelMax - 0.5 * q.pixels) / abs_sum);
    int64_t abs_q = 0, sum_q = 0;
    for (;; scale *= 0.999) {
      abs_q = sum_q = 0;
      for (int i = 0; i < q.pixels; ++i) {
        const int64_t w = std::llround(row[i] * scale);
        abs_q += std::llabs(w);
        sum_q += w;
      }
      if (kPixelMax * abs_q <= std::numeric_limits<int32_t>::max()) break;
    }
    q.bound[d] = kPixelMax * abs_q;
    q.dequant[d] = 1.0 / (255.0 * scale);
    // sum q p = sum q (p - 128) + 128 sum q: the centring goes into the offset.
    q.offset[d] -= kPixelCentre * double(sum_q) * q.dequant[d];
    const int g = d / kProjectionGroup, c = d % kProjectionGroup;
    for (int i = 0; i < q.pixels; ++i) {
      const int k = i / kProjectionChunk, lane = i % kProjectionChunk;
      q.packed[((size_t(g) * q.chunks + k) * kProjectionGroup + c) * kProjectionChunk + lane] =
          int16_t(std::llround(row[i] * scale));
    }
  }
  return q;
}

#if GT_HAVE_VNNI
namespace {

constexpr int kG = kProjectionGroup;

// Chunks [k0, k1) of I images against one group's kG components, adding to
// the I x kG int32 vectors in `sums`. One function with local accumulators,
// so that they live in registers (24 for I = 4) through the loop.
template <int I>
[[gnu::noinline]] void GroupChunks(const int16_t* __restrict w, const uint8_t* __restrict images, int pixels, int k0,
                                   int k1, __m512i* __restrict sums) {
  const __m512i centre = _mm512_set1_epi16(int16_t(kPixelCentre));
  __m512i acc[I][kG];
#pragma GCC unroll 8
  for (int i = 0; i < I; ++i)
#pragma GCC unroll 8
    for (int c = 0; c < kG; ++c) acc[i][c] = _mm512_load_si512(sums + i * kG + c);
  for (int k = k0; k < k1; ++k) {
    __m512i p[I];
#pragma GCC unroll 8
    for (int i = 0; i < I; ++i)
      p[i] = _mm512_sub_epi16(_mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(
                                  images + size_t(i) * pixels + size_t(k) * kProjectionChunk))),
                              centre);
    const int16_t* wk = w + size_t(k) * kG * kProjectionChunk;
#pragma GCC unroll 8
    for (int c = 0; c < kG; ++c) {
      __m512i wc = _mm512_loadu_si512(wk + c * kProjectionChunk);
      // Keep the weights in a register for all I images: as a memory operand
      // of every vpdpwssd the loads, not the multiplies, would set the pace.
      __asm__("" : "+v"(wc));
#pragma GCC unroll 8
      for (int i = 0; i < I; ++i) acc[i][c] = _mm512_dpwssd_epi32(acc[i][c], p[i], wc);
    }
  }
#pragma GCC unroll 8
  for (int i = 0; i < I; ++i)
#pragma GCC unroll 8
    for (int c = 0; c < kG; ++c) _mm512_store_si512(sums + i * kG + c, acc[i][c]);
}

// The last, partial chunk. Masked loads: the bytes past the last image may
// not be readable; the padding lanes become -128 but meet zero weights.
template <int I>
void GroupTail(const int16_t* w, const uint8_t* images, int pixels, __m512i* sums) {
  const int full = pixels / kProjectionChunk, tail = pixels % kProjectionChunk;
  if (tail == 0) return;
  const __mmask32 mask = (__mmask32(1) << tail) - 1;
  const __m512i centre = _mm512_set1_epi16(int16_t(kPixelCentre));
  const int16_t* wk = w + size_t(full) * kG * kProjectionChunk;
  for (int i = 0; i < I; ++i) {
    const __m512i p = _mm512_sub_epi16(
        _mm512_cvtepu8_epi16(_mm256_maskz_loadu_epi8(mask, images + size_t(i) * pixels + full * kProjectionChunk)),
        centre);
    for (int c = 0; c < kG; ++c)
      sums[i * kG + c] = _mm512_dpwssd_epi32(sums[i * kG + c], p, _mm512_loadu_si512(wk + c * kProjectionChunk));
  }
}

// I images x one group: exact int32 dot products into acc_out[i * stride + c].
template <int I>
void GroupBlock(const int16_t* w, int pixels, const uint8_t* images, int32_t* acc_out, int stride) {
  alignas(64) __m512i sums[I * kG];
  for (auto& v : sums) v = _mm512_setzero_si512();
  GroupChunks<I>(w, images, pixels, 0, pixels / kProjectionChunk, sums);
  GroupTail<I>(w, images, pixels, sums);
  for (int i = 0; i < I; ++i)
    for (int c = 0; c < kG; ++c) {
      // Through memory, not _mm512_reduce_add_epi32, which trips GCC 12's
      // -Wuninitialized on its own headers; it runs once per pass.
      alignas(64) int32_t lanes[16];
      _mm512_store_si512(lanes, sums[i * kG + c]);
      int32_t total = 0;
      for (int32_t v : lanes) total += v;
      acc_out[i * stride + c] = total;
    }
}

template <int I>
void ImageBlock(const QuantizedBasis& q, const uint8_t* images, float* features) {
  alignas(64) int32_t acc[I * kG];
  for (int g = 0; g < q.groups; ++g) {
    GroupBlock<I>(q.packed.data() + size_t(g) * q.chunks * kG * kProjectionChunk, q.pixels, images,
                     acc, kG);
    const int d0 = g * kG, d1 = std::min(q.dims, d0 + kG);
    for (int i = 0; i < I; ++i)
      for (int d = d0; d < d1; ++d)
        features[size_t(i) * q.dims + d] = float(double(acc[i * kG + d - d0]) * q.dequant[d] - q.offset[d]);
  }
}

}  // namespace
#endif

bool IntegerProjectionAvailable() {
#if GT_HAVE_VNNI
  static const bool ok = __builtin_cpu_supports("avx512vnni") && __builtin_cpu_supports("avx512bw");
  return ok;
#else
  return false;
#endif
}

void ProjectQuantized(const QuantizedBasis& q, const uint8_t* images, int n, float* features) {
  GT_CHECK(IntegerProjectionAvailable());
#if GT_HAVE_VNNI
  int i = 0;
  for (; i + 4 <= n; i += 4) ImageBlock<4>(q, images + size_t(i) * q.pixels, features + size_t(i) * q.dims);
  switch (n - i) {
    case 3: ImageBlock<3>(q, images + size_t(i) * q.pixels, features + size_t(i) * q.dims); break;
    case 2: ImageBlock<2>(q, images + size_t(i) * q.pixels, features + size_t(i) * q.dims); break;
    case 1: ImageBlock<1>(q, images + size_t(i) * q.pixels, features + size_t(i) * q.dims); break;
    default: break;
  }
#else
  (void)q, (void)images, (void)n, (void)features;
#endif
}

}  // namespace grasptune
