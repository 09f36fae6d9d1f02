// The int16 projection with AVX512-VNNI: vpdpwssd on zmm (32 int16 products
// summed in pairs into 16 int32 in one instruction). Built with -mavx512f
// -mavx512bw -mavx512vnni (CMake). 4 images x 6 components of accumulators,
// 4 pixel vectors and one weight vector in the 32 zmm registers.
#if defined(__x86_64__)
#include <immintrin.h>

#include "features/projection_kernel_isa.h"

#if !defined(__AVX512BW__) || !defined(__AVX512VNNI__)
#error "projection_kernel_avx512vnni.cpp needs -mavx512f -mavx512bw -mavx512vnni (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

#include "features/projection_kernel_zmm.inc"

struct Isa : ZmmOps {
  static V Dot(V acc, V p, V w) { return _mm512_dpwssd_epi32(acc, p, w); }
};

#include "features/projection_kernel_simd.inc"

}  // namespace

void SumsAvx512Vnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Sums(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
