// The int16 projection with AVX2: vpmaddwd (16 int16 products summed in
// pairs into 8 int32) and vpaddd. Built with -mavx2 -mno-avx512f (CMake),
// so that it is AVX2 code even in a -march=native build on an AVX-512 host.
// The 16 ymm registers hold 2 images x 6 components of accumulators, 2 pixel
// vectors, one weight vector (each loaded once for both images: with the
// weights as memory operands the loads set the pace, 30% slower) and the
// products.
#if defined(__x86_64__)
#include <immintrin.h>

#include "features/projection_kernel_isa.h"

#if !defined(__AVX2__) || defined(__AVX512F__)
#error "projection_kernel_avx2.cpp needs -mavx2 -mno-avx512f (see CMakeLists.txt)"
#endif

namespace grasptune::int16 {
namespace {

#include "features/projection_kernel_ymm.inc"

struct Isa : YmmOps {
  static V Dot(V acc, V p, V w) { return _mm256_add_epi32(acc, _mm256_madd_epi16(p, w)); }
};

#include "features/projection_kernel_simd.inc"

}  // namespace

void SumsAvx2(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  Sums(q, images, n, sums);
}

}  // namespace grasptune::int16
#endif
