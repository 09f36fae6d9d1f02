// The portable int16 projection: plain loops, one component of one image at
// a time. The other kernels are checked against it bit for bit
// (tests/features/projection_kernels_test.cpp). No C++ library: see
// projection_kernel_isa.h.
#include "features/projection_kernel_isa.h"

namespace grasptune::int16 {

void SumsReference(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  const int dims = q.groups * kGroup;
  for (int i = 0; i < n; ++i) {
    const uint8_t* p = images + long(i) * q.pixels;
    for (int e = 0; e < dims; ++e) {
      const int g = e / kGroup, c = e % kGroup;
      // |sum| < 255 * 2^31: exact in int64, then taken modulo 2^32.
      int64_t s = 0;
      for (int k = 0; k < q.chunks; ++k) {
        const int16_t* w = q.packed + ((long(g) * q.chunks + k) * kGroup + c) * kChunk;
        const int j0 = k * kChunk;
        const int lanes = q.pixels - j0 < kChunk ? q.pixels - j0 : kChunk;
        for (int lane = 0; lane < lanes; ++lane) s += int64_t(w[lane]) * p[j0 + lane];
      }
      sums[long(i) * dims + e] = int32_t(uint32_t(uint64_t(s)));
    }
  }
}

}  // namespace grasptune::int16
