// The int16 projection with AVX-VNNI (VEX-encoded vpdpwssd on ymm: 16 int16
// products summed in pairs into 8 int32 in one instruction), for CPUs with
// AVX-VNNI but without AVX-512 (Alder Lake and later). Built with -mavxvnni
// -mno-avx512f (CMake). 2 images x 6 components of accumulators, 2 pixel
// vectors and one weight vector (loaded once for both images) fill 15 of the
// 16 ymm registers.
#if defined(__x86_64__)
#include <immintrin.h>

#include "bank/projection_kernel_isa.h"

#if !defined(__AVXVNNI__) || defined(__AVX512F__)
#error "projection_kernel_avxvnni.cpp needs -mavxvnni -mno-avx512f (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

struct Isa {
  using V = __m256i;
  static constexpr int kLanes = 16, kImages = 2;
  static V Zero() { return _mm256_setzero_si256(); }
  static V Pixels(const uint8_t* p) {
    return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static V Weights(const int16_t* w) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w)); }
  static V Dot(V acc, V p, V w) { return _mm256_dpwssd_avx_epi32(acc, p, w); }
  static int32_t Sum(V v) {
    alignas(32) int32_t lanes[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), v);
    uint32_t total = 0;  // modulo 2^32, like the vector adds
    for (int32_t x : lanes) total += uint32_t(x);
    return int32_t(total);
  }
};

#include "bank/projection_kernel_simd.inc"

}  // namespace

void SumsAvxVnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Run<Isa::kImages>(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
