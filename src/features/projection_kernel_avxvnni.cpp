// The int16 projection with AVX-VNNI (VEX-encoded vpdpwssd on ymm: 16 int16
// products summed in pairs into 8 int32 in one instruction), for CPUs with
// AVX-VNNI but without AVX-512 (Alder Lake and later). Built with -mavxvnni
// -mno-avx512f (CMake). 2 images x 6 components of accumulators, 2 pixel
// vectors and one weight vector (loaded once for both images) fill 15 of the
// 16 ymm registers.
#if defined(__x86_64__)
#include <immintrin.h>

#include "features/projection_kernel_isa.h"

#if !defined(__AVXVNNI__) || defined(__AVX512F__)
#error "projection_kernel_avxvnni.cpp needs -mavxvnni -mno-avx512f (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

#include "features/projection_kernel_ymm.inc"

struct Isa : YmmOps {
  static V Dot(V acc, V p, V w) { return _mm256_dpwssd_avx_epi32(acc, p, w); }
};

#include "features/projection_kernel_simd.inc"

}  // namespace

void SumsAvxVnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Sums(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
