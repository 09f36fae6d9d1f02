// What the two 256-bit kernels (avx2, avxvnni) share: loads, the zero and the
// horizontal sum. Included inside each kernel file's anonymous namespace, so
// every copy is compiled with that file's flags and stays internal; each file
// adds only its Dot.
struct YmmOps {
  using V = __m256i;
  static constexpr int kLanes = 16, kImages = 2;
  static V Zero() { return _mm256_setzero_si256(); }
  static V Pixels(const uint8_t* p) {
    return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static V Weights(const int16_t* w) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w)); }
  static int32_t Sum(V v) {
    alignas(32) int32_t lanes[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), v);
    uint32_t total = 0;  // modulo 2^32, like the vector adds
    for (int32_t x : lanes) total += uint32_t(x);
    return int32_t(total);
  }
};
