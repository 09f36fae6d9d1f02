#pragma once
// The entry points of the int16 projection kernels, one per instruction set,
// each in its own translation unit (projection_kernel_<isa>.cpp) built with
// that instruction set's flags. Only <cstdint> here and no C++ library in
// those files: an inline function compiled with AVX-512 in one of them could
// otherwise be the copy the linker keeps for the whole program.
#include <cstdint>

namespace grasptune::int16 {

// Components are packed in groups that one micro-kernel pass keeps in
// registers (kGroup components x up to 4 images of accumulators).
inline constexpr int kGroup = 6;
inline constexpr int kChunk = 32;  // int16 lanes of one zmm, two ymm
// The projection is of centred pixels, p - 128 in [-128, 127] (half the
// range of p, hence twice the scale under the overflow bound).
inline constexpr int kPixelCentre = 128;

// A packed basis as the kernels see it: groups x chunks x kGroup x kChunk
// weights, one group's weights for one chunk of pixels contiguous; the
// padding weights (past `pixels`, past the last component) are 0.
struct PackedBasis {
  const int16_t* packed = nullptr;
  int pixels = 0, chunks = 0, groups = 0;
};

// Exact sums: for each of n images (n * pixels bytes, contiguous) and each
// packed component e < groups * kGroup,
//   sums[i * groups * kGroup + e] = sum_j w_e,j * p_i,j   modulo 2^32,
// of the pixels as they are (the caller subtracts 128 sum_j w_e,j, also
// modulo 2^32: the centred sum is within int32, so that gives it exactly).
// Modular sums do not depend on the order of the additions, and vector adds
// wrap: every kernel gives the same integers, whatever its blocking.
using SumsFn = void (*)(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);

void SumsReference(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);
#if defined(__x86_64__)
void SumsAvx2(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);
void SumsAvx512Bw(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);
void SumsAvx512Vnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);
void SumsAvxVnni(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums);
#endif

}  // namespace grasptune::int16
