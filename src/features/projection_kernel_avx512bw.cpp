// The int16 projection with AVX-512BW: vpmaddwd on zmm (32 int16 products
// summed in pairs into 16 int32) and vpaddd, for AVX-512 CPUs without VNNI
// (Skylake-X). Built with -mavx512f -mavx512bw (CMake). 4 images x 6
// components of accumulators, 4 pixel vectors, one weight vector and the
// products in the 32 zmm registers.
#if defined(__x86_64__)
#include <immintrin.h>

#include "features/projection_kernel_isa.h"

#if !defined(__AVX512BW__)
#error "projection_kernel_avx512bw.cpp needs -mavx512f -mavx512bw (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

#include "features/projection_kernel_zmm.inc"

struct Isa : ZmmOps {
  static V Dot(V acc, V p, V w) { return _mm512_add_epi32(acc, _mm512_madd_epi16(p, w)); }
};

#include "features/projection_kernel_simd.inc"

}  // namespace

void SumsAvx512Bw(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Sums(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
