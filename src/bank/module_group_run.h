#pragma once
// The templates behind ModuleGroup::EvaluateIn, for the lanes of
// bank/lanes.h. module_group.cpp instantiates them for lanes::FastLanes
// (ModuleGroup::Evaluate); a test includes this header to run them with
// lanes::PortableLanes in its own code, so that the library does not carry
// a second evaluator only the tests call.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bank/lanes.h"
#include "bank/module_group.h"

namespace grasptune {
namespace module_group_detail {

inline constexpr int L8 = lanes::kLanes;
static_assert(ModuleGroup::kMaxModules == L8);

// For each of S samples s: out_s[o] = b_s[o] + sum_k in_s,k * w[k][o] for
// outputs o0 .. o0 + NO - 1, k ascending, S x NO accumulators in registers.
// in_s,k is a scalar broadcast to every lane (kShared: the image's features)
// or a lane vector. b_s may be out_s.
template <class L, bool kShared, int S, int NO>
void DenseBlock(const float* const* in, int in_dim, const float* w, int out_dim, const float* const* b, int o0,
                float* const* out) {
  using V = typename L::V;
  // Unrolled (GCC would otherwise turn the first loop into a memcpy through
  // the stack, a `rep movsq` slower than the block's work).
  V acc[S][NO];
#pragma GCC unroll 4
  for (int s = 0; s < S; ++s)
#pragma GCC unroll 16
    for (int j = 0; j < NO; ++j) acc[s][j] = L::Load(b[s] + (o0 + j) * L8);
  for (int k = 0; k < in_dim; ++k) {
    V a[S];
#pragma GCC unroll 4
    for (int s = 0; s < S; ++s) {
      if constexpr (kShared)
        a[s] = L::Broadcast(in[s][k]);
      else
        a[s] = L::Load(in[s] + k * L8);
    }
    const float* wk = w + (size_t(k) * out_dim + o0) * L8;
#pragma GCC unroll 16
    for (int j = 0; j < NO; ++j) {
      const V wj = L::Load(wk + j * L8);
#pragma GCC unroll 4
      for (int s = 0; s < S; ++s) acc[s][j] = L::Fma(a[s], wj, acc[s][j]);
    }
  }
#pragma GCC unroll 4
  for (int s = 0; s < S; ++s)
#pragma GCC unroll 16
    for (int j = 0; j < NO; ++j) L::Store(out[s] + (o0 + j) * L8, acc[s][j]);
}

// DenseBlock<..., NO> for the NO == size, NO <= N.
template <class L, bool kShared, int S, int N>
void DenseBlockOfSize(int size, const float* const* in, int in_dim, const float* w, int out_dim,
                      const float* const* b, int o0, float* const* out) {
  if (size == N)
    DenseBlock<L, kShared, S, N>(in, in_dim, w, out_dim, b, o0, out);
  else if constexpr (N > 1)
    DenseBlockOfSize<L, kShared, S, N - 1>(size, in, in_dim, w, out_dim, b, o0, out);
}

// The outputs in blocks of at most 12 / S (accumulators in registers), as
// even as possible: small blocks would be a few long chains of dependent
// multiply-adds, waiting on the latency instead of the units.
template <class L, bool kShared, int S>
void Dense(const float* const* in, int in_dim, const float* w, int out_dim, const float* const* b,
           float* const* out) {
  constexpr int kMaxBlock = 12 / S;
  const int blocks = (out_dim + kMaxBlock - 1) / kMaxBlock;
  for (int q = 0, o = 0; q < blocks; ++q) {
    const int size = out_dim / blocks + (q < out_dim % blocks ? 1 : 0);
    DenseBlockOfSize<L, kShared, S, kMaxBlock>(size, in, in_dim, w, out_dim, b, o, out);
    o += size;
  }
}

template <class L>
void TanhLanes(float* v, int count) {
  for (int u = 0; u < count; ++u) L::Store(v + u * L8, L::Tanh(L::Load(v + u * L8)));
}

// Samples whose reconstruction errors are summed together.
inline constexpr int kErrorBatch = 4;

// For n <= kErrorBatch passes at once, lane j of pass i:
// e_i,j = sum_d (x_i,d,j - y_i,d,j)^2, d ascending from +0, one fused
// multiply-add per term. x is pass i's features, a scalar broadcast to every
// lane at x[i * dims + d] (kShared) or lane vectors at x[(i * dims + d) * 8].
// Each pass's errors go to `store(i, lane errors)`.
template <class L, bool kShared, class Store>
void ErrorChains(const float* x, const float* y, int n, int dims, Store store) {
  using V = typename L::V;
  V e[kErrorBatch];
  for (int i = 0; i < kErrorBatch; ++i) e[i] = L::Broadcast(0.0f);
  for (int d = 0; d < dims; ++d)
    for (int i = 0; i < kErrorBatch; ++i)
      if (i < n) {
        const size_t at = size_t(i) * dims + d;
        const V xd = kShared ? L::Broadcast(x[at]) : L::Load(x + at * L8);
        const V r = L::Sub(xd, L::Load(y + at * L8));
        e[i] = L::Fma(r, r, e[i]);
      }
  for (int i = 0; i < n; ++i) {
    alignas(32) float err[L8];
    L::Store(err, e[i]);
    store(i, err);
  }
}

}  // namespace module_group_detail

template <class L, int S, bool kPacked>
void ModuleGroup::Step(const float* features, int n, int i, float* poses, int pose_stride, GroupScratch& s) const {
  using namespace module_group_detail;
  using V = typename L::V;
  using I = typename L::I;
  constexpr int A = kNumAngles;
  static_assert(A % 8 == 0);
  const int means = kernels_ * A;  // columns of wm_
  const int per_pass = samples_per_pass();
  const float *x[S], *b1[S], *bl[S], *c1[S], *c2[S];
  float *h[S], *lg[S], *t[S], *tm[S], *fh[S], *y[S];
  for (int k = 0; k < S; ++k) {
    if constexpr (kPacked) {
      // Lane j reads sample j / w of the pass (a sample past the last one
      // repeats it; its results are not stored).
      float* xl = s.lane_features.data() + size_t((i + k) % kErrorBatch) * dims_ * L8;
      for (int j = 0; j < L8; ++j) {
        const float* xs = features + size_t(std::min((i + k) * per_pass + j / width_, n - 1)) * dims_;
        for (int d = 0; d < dims_; ++d) xl[d * L8 + j] = xs[d];
      }
      x[k] = xl;
    } else {
      x[k] = features + size_t(i + k) * dims_;
    }
    b1[k] = b1_.data();
    bl[k] = bl_.data();
    c1[k] = c1_.data();
    c2[k] = c2_.data();
    h[k] = s.hidden.data() + size_t(k) * hidden_ * L8;
    lg[k] = s.logits.data() + size_t(k) * kernels_ * L8;
    t[k] = s.poses.data() + size_t(k) * A * L8;      // 16 x 8: angle a of lane j at [a * 8 + j]
    tm[k] = s.by_module.data() + size_t(k) * A * L8;  // 8 x 16: [j * 16 + a]
    fh[k] = s.forward_hidden.data() + size_t(k) * forward_hidden_ * L8;
    y[k] = s.expected.data() + size_t((i + k) % kErrorBatch) * dims_ * L8;
  }
  // Inverse model: hidden layer, mixing logits, the most probable kernel
  // (the first of the largest logits, as MostProbableKernel).
  Dense<L, !kPacked, S>(x, dims_, w1_.data(), hidden_, b1, h);
  for (int k = 0; k < S; ++k) TanhLanes<L>(h[k], hidden_);
  Dense<L, false, S>(h, hidden_, wl_.data(), kernels_, bl, lg);
  alignas(32) int32_t best_kernel[S][L8];
  for (int k = 0; k < S; ++k) {
    V best = L::Load(lg[k]);
    I index = L::Zeros();
    for (int c = 1; c < kernels_; ++c) L::ArgmaxStep(L::Load(lg[k] + c * L8), c, &best, &index);
    L::StoreIndex(best_kernel[k], index);
  }
  // That kernel's mean, module by module (eight angles per vector, four
  // modules at a time for independent chains), then into lanes for the skip
  // path and the clamp; the same operations per angle as the reference.
  for (int k = 0; k < S; ++k) {
    for (int j0 = 0; j0 < L8; j0 += 4) {
      V acc[4][A / 8];
      const float* wm[4];
      for (int j = 0; j < 4; ++j) {
        const int c0 = best_kernel[k][j0 + j] * A;
        wm[j] = wm_.data() + size_t(j0 + j) * hidden_ * means + c0;
        for (int a = 0; a < A / 8; ++a) acc[j][a] = L::Load(bm_.data() + size_t(j0 + j) * means + c0 + a * 8);
      }
      for (int u = 0; u < hidden_; ++u)
        for (int j = 0; j < 4; ++j) {
          const V hu = L::Broadcast(h[k][u * L8 + j0 + j]);
          for (int a = 0; a < A / 8; ++a)
            acc[j][a] = L::Fma(hu, L::Load(wm[j] + size_t(u) * means + a * 8), acc[j][a]);
        }
      for (int j = 0; j < 4; ++j)
        for (int a = 0; a < A / 8; ++a) L::Store(tm[k] + (j0 + j) * A + a * 8, acc[j][a]);
    }
    for (int a0 = 0; a0 < A; a0 += 8) L::Transpose(tm[k] + a0, A, t[k] + a0 * L8, L8);
  }
  if (skip_) Dense<L, !kPacked, S>(x, dims_, skip_w_.data(), A, t, t);
  for (int k = 0; k < S; ++k) {
    if (clamp_)
      for (int a = 0; a < A; ++a)
        L::Store(t[k] + a * L8, L::Clamp(L::Load(t[k] + a * L8), L::Load(pose_min_.data() + a * L8),
                                         L::Load(pose_max_.data() + a * L8)));
    if (skip_ || clamp_)
      for (int a0 = 0; a0 < A; a0 += 8) L::Transpose(t[k] + a0 * L8, L8, tm[k] + a0, A);
    if constexpr (kPacked) {
      for (int p = 0; p < per_pass; ++p) {
        const int sample = (i + k) * per_pass + p;
        if (sample < n)
          std::copy(tm[k] + size_t(p) * width_ * A, tm[k] + (size_t(p) * width_ + size_) * A,
                    poses + size_t(sample) * pose_stride);
      }
    } else {
      std::copy(tm[k], tm[k] + size_t(size_) * A, poses + size_t(i + k) * pose_stride);
    }
  }
  // Forward model; its output waits in `expected` for the error chains.
  Dense<L, false, S>(t, A, f1_.data(), forward_hidden_, c1, fh);
  for (int k = 0; k < S; ++k) TanhLanes<L>(fh[k], forward_hidden_);
  Dense<L, false, S>(fh, forward_hidden_, f2_.data(), dims_, c2, y);
}

template <class L, bool kPacked>
void ModuleGroup::Run(const float* features, int n, float* poses, int pose_stride, float* errors, int error_stride,
                      GroupScratch& s) const {
  using namespace module_group_detail;
  constexpr int kPair = 2;  // passes side by side in every layer (7% faster than one)
  const int per_pass = samples_per_pass();
  const int passes = kPacked ? (n + per_pass - 1) / per_pass : n;
  if constexpr (kPacked) s.lane_features.resize(size_t(kErrorBatch) * dims_ * L8);
  s.hidden.resize(size_t(kPair) * hidden_ * L8);
  s.logits.resize(size_t(kPair) * kernels_ * L8);
  s.poses.resize(size_t(kPair) * kNumAngles * L8);
  s.by_module.resize(size_t(kPair) * kNumAngles * L8);
  s.forward_hidden.resize(size_t(kPair) * forward_hidden_ * L8);
  s.expected.resize(size_t(kErrorBatch) * dims_ * L8);
  static_assert(kErrorBatch % kPair == 0);
  for (int i = 0; i < passes;) {
    const int step = i + kPair <= passes ? kPair : 1;
    if (step == kPair)
      Step<L, kPair, kPacked>(features, n, i, poses, pose_stride, s);
    else
      Step<L, 1, kPacked>(features, n, i, poses, pose_stride, s);
    i += step;
    // The errors are one chain of dependent multiply-adds per lane (d
    // ascending, as the reference): kErrorBatch passes' chains side by side.
    if (i % kErrorBatch == 0 || i == passes) {
      const int i0 = (i - 1) - (i - 1) % kErrorBatch;
      if constexpr (kPacked) {
        ErrorChains<L, false>(s.lane_features.data(), s.expected.data(), i - i0, dims_, [&](int q, const float* e) {
          for (int p = 0; p < per_pass; ++p) {
            const int sample = (i0 + q) * per_pass + p;
            if (sample < n)
              for (int j = 0; j < size_; ++j) errors[size_t(sample) * error_stride + j] = e[p * width_ + j];
          }
        });
      } else {
        ErrorChains<L, true>(features + size_t(i0) * dims_, s.expected.data(), i - i0, dims_,
                             [&](int q, const float* e) {
                               for (int j = 0; j < size_; ++j) errors[size_t(i0 + q) * error_stride + j] = e[j];
                             });
      }
    }
  }
}

template <class L>
void ModuleGroup::EvaluateIn(const float* features, int n, float* poses, int pose_stride, float* errors,
                             int error_stride, GroupScratch& s) const {
  if (samples_per_pass() > 1)
    Run<L, true>(features, n, poses, pose_stride, errors, error_stride, s);
  else
    Run<L, false>(features, n, poses, pose_stride, errors, error_stride, s);
}

}  // namespace grasptune
