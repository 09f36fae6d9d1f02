#pragma once
// Eight float lanes (one per module of a ModuleGroup, or eight angles of one
// module): the few operations its evaluator needs, each an IEEE operation per
// lane with no cross-lane arithmetic (a transpose only moves bits), so a lane's result is the bits a scalar loop of std::fma, min,
// max and the 8-float Eigen tanh would give (CompiledModule::Evaluate).
//   PortableLanes  plain arrays, any CPU (also the reference in the tests)
//   Avx2Lanes      __m256 with FMA, in builds whose baseline has AVX2 + FMA
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <Eigen/Core>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define GRASPTUNE_HAVE_AVX2_LANES 1
#endif

namespace grasptune::lanes {

inline constexpr int kLanes = 8;

// tanh of 8 floats through Eigen's 8-float array (the evaluator's one tanh).
inline void Tanh8(float* v) {
  using Packet = Eigen::Array<float, kLanes, 1>;
  Packet p;
  std::memcpy(p.data(), v, sizeof(float) * kLanes);
  const Packet q = p.tanh();
  std::memcpy(v, q.data(), sizeof(float) * kLanes);
}

struct PortableLanes {
  struct V {
    float v[kLanes];
  };
  struct I {
    int32_t v[kLanes];
  };
  static V Load(const float* p) {
    V r;
    std::memcpy(r.v, p, sizeof r.v);
    return r;
  }
  static void Store(float* p, V a) { std::memcpy(p, a.v, sizeof a.v); }
  static V Broadcast(float x) {
    V r;
    std::fill(r.v, r.v + kLanes, x);
    return r;
  }
  static V Fma(V a, V b, V c) {
    for (int j = 0; j < kLanes; ++j) c.v[j] = std::fma(a.v[j], b.v[j], c.v[j]);
    return c;
  }
  static V Sub(V a, V b) {
    for (int j = 0; j < kLanes; ++j) a.v[j] -= b.v[j];
    return a;
  }
  // std::min(std::max(t, lo), hi) per lane (NaN stays NaN).
  static V Clamp(V t, V lo, V hi) {
    for (int j = 0; j < kLanes; ++j) t.v[j] = std::min(std::max(t.v[j], lo.v[j]), hi.v[j]);
    return t;
  }
  static V Tanh(V a) {
    Tanh8(a.v);
    return a;
  }
  // Where x > best (ordered: never for NaN): best = x, index = k.
  static void ArgmaxStep(V x, int k, V* best, I* index) {
    for (int j = 0; j < kLanes; ++j)
      if (x.v[j] > best->v[j]) best->v[j] = x.v[j], index->v[j] = k;
  }
  static I Zeros() { return I{}; }
  static void StoreIndex(int32_t* p, I a) { std::memcpy(p, a.v, sizeof a.v); }
  // out[c * out_stride + r] = in[r * in_stride + c] for an 8 x 8 block.
  static void Transpose(const float* in, int in_stride, float* out, int out_stride) {
    for (int r = 0; r < kLanes; ++r)
      for (int c = 0; c < kLanes; ++c) out[c * out_stride + r] = in[r * in_stride + c];
  }
};

#if defined(GRASPTUNE_HAVE_AVX2_LANES)
struct Avx2Lanes {
  using V = __m256;
  using I = __m256i;
  static V Load(const float* p) { return _mm256_loadu_ps(p); }
  static void Store(float* p, V a) { _mm256_storeu_ps(p, a); }
  static V Broadcast(float x) { return _mm256_set1_ps(x); }
  static V Fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static V Sub(V a, V b) { return _mm256_sub_ps(a, b); }
  // maxps(lo, t) is (lo > t ? lo : t), std::max(t, lo); minps(hi, v) is
  // (hi < v ? hi : v), std::min(v, hi): the same bits, NaN and zeros included.
  static V Clamp(V t, V lo, V hi) { return _mm256_min_ps(hi, _mm256_max_ps(lo, t)); }
  static V Tanh(V a) {
    alignas(32) float v[kLanes];
    _mm256_store_ps(v, a);
    Tanh8(v);
    return _mm256_load_ps(v);
  }
  static void ArgmaxStep(V x, int k, V* best, I* index) {
    const V gt = _mm256_cmp_ps(x, *best, _CMP_GT_OQ);
    *best = _mm256_blendv_ps(*best, x, gt);
    *index = _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(*index), _mm256_castsi256_ps(_mm256_set1_epi32(k)), gt));
  }
  static I Zeros() { return _mm256_setzero_si256(); }
  static void StoreIndex(int32_t* p, I a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a); }
  static void Transpose(const float* in, int in_stride, float* out, int out_stride) {
    V r[kLanes], t[kLanes], u[kLanes];
    for (int k = 0; k < kLanes; ++k) r[k] = _mm256_loadu_ps(in + k * in_stride);
    for (int k = 0; k < kLanes; k += 2) {
      t[k] = _mm256_unpacklo_ps(r[k], r[k + 1]);
      t[k + 1] = _mm256_unpackhi_ps(r[k], r[k + 1]);
    }
    for (int k = 0; k < kLanes; k += 4) {
      u[k] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(1, 0, 1, 0));
      u[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(3, 2, 3, 2));
      u[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(1, 0, 1, 0));
      u[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(3, 2, 3, 2));
    }
    for (int k = 0; k < 4; ++k) {
      _mm256_storeu_ps(out + k * out_stride, _mm256_permute2f128_ps(u[k], u[k + 4], 0x20));
      _mm256_storeu_ps(out + (k + 4) * out_stride, _mm256_permute2f128_ps(u[k], u[k + 4], 0x31));
    }
  }
};
using FastLanes = Avx2Lanes;
#else
using FastLanes = PortableLanes;
#endif

}  // namespace grasptune::lanes
