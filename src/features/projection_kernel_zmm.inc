// What the two 512-bit kernels (avx512bw, avx512vnni) share: loads, the zero
// and the horizontal sum. Included inside each kernel file's anonymous
// namespace, so every copy is compiled with that file's flags and stays
// internal; each file adds only its Dot.
struct ZmmOps {
  using V = __m512i;
  static constexpr int kLanes = 32, kImages = 4;
  static V Zero() { return _mm512_setzero_si512(); }
  static V Pixels(const uint8_t* p) {
    return _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static V Weights(const int16_t* w) { return _mm512_loadu_si512(w); }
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
