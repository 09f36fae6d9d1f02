// The int16 projection with AVX512-VNNI: vpdpwssd on zmm (32 int16 products
// summed in pairs into 16 int32 in one instruction). Built with -mavx512f
// -mavx512bw -mavx512vnni (CMake). 4 images x 6 components of accumulators,
// 4 pixel vectors and one weight vector in the 32 zmm registers.
#if defined(__x86_64__)
#include <immintrin.h>

#include "bank/projection_kernel_isa.h"

#if !defined(__AVX512BW__) || !defined(__AVX512VNNI__)
#error "projection_kernel_avx512vnni.cpp needs -mavx512f -mavx512bw -mavx512vnni (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

struct Isa {
  using V = __m512i;
  static constexpr int kLanes = 32, kImages = 4;
  static V Zero() { return _mm512_setzero_si512(); }
  static V Pixels(const uint8_t* p) {
    return _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static V Weights(const int16_t* w) { return _mm512_loadu_si512(w); }
  static V Dot(V acc, V p, V w) { return _mm512_dpwssd_epi32(acc, p, w); }
  // Through memory, not _mm512_reduce_add_epi32, which trips GCC 12's
  // -Wuninitialized on its own headers; it runs once per pass.
  static int32_t Sum(V v) {
    alignas(64) int32_t lanes[16];
    _mm512_store_si512(lanes, v);
    uint32_t total = 0;  // modulo 2^32, like the vector adds
    for (int32_t x : lanes) total += uint32_t(x);
    return int32_t(total);
  }
};

#include "bank/projection_kernel_simd.inc"

}  // namespace

void SumsAvx512Vnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Run<Isa::kImages>(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
