// The SIMD int16 projection, shared by the kernels of each instruction set.
// Included by projection_kernel_<isa>.cpp inside an unnamed namespace, after
// the file has defined `struct Isa`:
//   using V                    the vector type (of int32 accumulators)
//   kLanes                     int16 lanes of one V (16 or 32)
//   kImages                    images per pass (accumulators: kImages x kGroup)
//   V Zero()
//   V Pixels(const uint8_t*)   kLanes bytes, widened to int16
//   V Weights(const int16_t*)  kLanes weights
//   V Dot(V acc, V p, V w)     acc + pairwise products of p and w, in int32
//                              lanes that wrap around (modulo 2^32)
//   int32_t Sum(V)             the sum of the lanes, modulo 2^32
// Everything here has internal linkage, so nothing built with this file's
// flags can stand in for code of another file.

constexpr int kParts = kChunk / Isa::kLanes;
using V = Isa::V;

// Chunks [k0, k1) of I images (image i at images + i * stride) against one
// group's kGroup components, adding to the I x kGroup vectors in `sums`. One
// function with local accumulators, so that they live in registers.
template <int I>
[[gnu::noinline]] void GroupChunks(const int16_t* __restrict w, const uint8_t* __restrict images, long stride,
                                   int k0, int k1, V* __restrict sums) {
  V acc[I][kGroup];
#pragma GCC unroll 8
  for (int i = 0; i < I; ++i)
#pragma GCC unroll 8
    for (int c = 0; c < kGroup; ++c) acc[i][c] = sums[i * kGroup + c];
  for (int k = k0; k < k1; ++k) {
#pragma GCC unroll 2
    for (int part = 0; part < kParts; ++part) {
      V p[I];
#pragma GCC unroll 8
      for (int i = 0; i < I; ++i) p[i] = Isa::Pixels(images + i * stride + long(k) * kChunk + part * Isa::kLanes);
      const int16_t* wk = w + long(k) * kGroup * kChunk + part * Isa::kLanes;
#pragma GCC unroll 8
      for (int c = 0; c < kGroup; ++c) {
        V wc = Isa::Weights(wk + c * kChunk);
        // Keep the weights in a register for all I images: as a memory
        // operand of every product the loads, not the multiplies, would set
        // the pace.
        __asm__("" : "+v"(wc));
#pragma GCC unroll 8
        for (int i = 0; i < I; ++i) acc[i][c] = Isa::Dot(acc[i][c], p[i], wc);
      }
      // Each accumulator in a register after each part of a chunk: left to
      // itself, GCC adds the parts' products first and keeps the
      // accumulators on the stack.
      if constexpr (kParts > 1)
#pragma GCC unroll 8
        for (int i = 0; i < I; ++i)
#pragma GCC unroll 8
          for (int c = 0; c < kGroup; ++c) __asm__("" : "+v"(acc[i][c]));
    }
  }
#pragma GCC unroll 8
  for (int i = 0; i < I; ++i)
#pragma GCC unroll 8
    for (int c = 0; c < kGroup; ++c) sums[i * kGroup + c] = acc[i][c];
}

// `count` images I at a time, then the rest with fewer, over chunks [k0, k1)
// of one group, adding to their accumulators in memory.
template <int I>
void AnyImages(int count, const int16_t* w, const uint8_t* images, long stride, int k0, int k1, V* acc) {
  for (; count >= I; count -= I, images += I * stride, acc += I * kGroup) GroupChunks<I>(w, images, stride, k0, k1, acc);
  if constexpr (I > 1)
    if (count > 0) AnyImages<I - 1>(count, w, images, stride, k0, k1, acc);
}

// Images in blocks of kBlockImages, and for each group chunks of pixels in
// blocks of `block_chunks`. With many images (the Gram matrix of
// features/integer_gram.cpp) blocks of kBlockChunks chunks keep the group's
// weights for one block (6 x 2048 int16, 24 kB) in the L1 cache while every
// image of the block passes; unblocked (block_chunks = all of them), each
// pass of I images streams all of a group's weights (159 kB for 13,230
// pixels) from L2. The accumulators wait in memory between pixel blocks.
// Every addition is modulo 2^32, so the sums do not depend on the blocking.
constexpr int kBlockImages = 32, kBlockChunks = 64;

template <int I>
void RunBlocked(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums, int block_chunks) {
  const int full = q.pixels / kChunk, tail = q.pixels % kChunk, dims = q.groups * kGroup;
  alignas(64) V acc[kBlockImages * kGroup];
  alignas(64) uint8_t last[kBlockImages][kChunk];
  for (int i0 = 0; i0 < n; i0 += kBlockImages) {
    const int m = n - i0 < kBlockImages ? n - i0 : kBlockImages;
    const uint8_t* block = images + long(i0) * q.pixels;
    // The last, partial chunk goes through a copy: the bytes past the last
    // image may not be readable. Its padding meets zero weights.
    if (tail)
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < kChunk; ++j) last[i][j] = j < tail ? block[long(i) * q.pixels + full * kChunk + j] : 0;
    for (int g = 0; g < q.groups; ++g) {
      const int16_t* w = q.packed + long(g) * q.chunks * kGroup * kChunk;
      for (int e = 0; e < m * kGroup; ++e) acc[e] = Isa::Zero();
      for (int k0 = 0; k0 < full; k0 += block_chunks)
        AnyImages<I>(m, w, block, q.pixels, k0, k0 + block_chunks < full ? k0 + block_chunks : full, acc);
      if (tail) AnyImages<I>(m, w + long(full) * kGroup * kChunk, &last[0][0], kChunk, 0, 1, acc);
      for (int i = 0; i < m; ++i)
        for (int c = 0; c < kGroup; ++c) sums[long(i0 + i) * dims + g * kGroup + c] = Isa::Sum(acc[i * kGroup + c]);
    }
  }
}

// The kernel's entry: pixel blocks for many images only (for a few, no
// weights are reused to pay for them).
constexpr int kBlockedFrom = 16;

void Sums(const PackedBasis& q, const uint8_t* images, int n, int32_t* sums) {
  RunBlocked<Isa::kImages>(q, images, n, sums, n >= kBlockedFrom ? kBlockChunks : q.chunks);
}
