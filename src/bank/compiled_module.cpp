#include "bank/compiled_module.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "bank/lanes.h"
#include "nn/mdn_core.h"
#include "util/error.h"

namespace grasptune {
namespace {

// One dense layer y = W z + b of the nn layout (per layer: W as an out x in
// column-major block, then the out biases), with z = (x - mean) / scale folded
// in: y = (W diag(1/scale)) x + (b - W (mean / scale)). Returned transposed
// (in x out) for row-major batches: Y = X W^T.
void FoldLayer(const double* w, int in, int out, const Eigen::RowVectorXd* mean, const Eigen::RowVectorXd* scale,
               RowMatrixF* wt, Eigen::RowVectorXf* bias) {
  Eigen::Map<const Eigen::MatrixXd> W(w, out, in);
  Eigen::Map<const Eigen::VectorXd> b(w + out * in, out);
  Eigen::MatrixXd Wf = W;
  Eigen::VectorXd bf = b;
  if (mean) {
    Eigen::VectorXd inv = scale->transpose().cwiseInverse();
    Wf = W * inv.asDiagonal();
    bf = b - Wf * mean->transpose();
  }
  *wt = Wf.transpose().cast<float>();
  *bias = bf.transpose().cast<float>();
}

// One dense layer for one sample, out = b + sum_k in[k] * W(k, :) with W
// row-major (in_dim x out_dim): k ascending, one fused multiply-add per term.
// Every sample gets exactly these operations whatever the batch size, the
// thread, or where its row lies in memory (a GEMM would pick its kernel and
// its summation order by the batch shape; an Eigen vector expression peels
// unaligned elements into scalar code by address).
void DenseRow(const float* __restrict in, int in_dim, const RowMatrixF& w, const Eigen::RowVectorXf& b,
              float* __restrict out) {
  const int out_dim = int(w.cols());
  const float* __restrict bias = b.data();
  for (int h = 0; h < out_dim; ++h) out[h] = bias[h];
  for (int k = 0; k < in_dim; ++k) {
    const float a = in[k];
    const float* __restrict wk = w.data() + size_t(k) * out_dim;
    for (int h = 0; h < out_dim; ++h) out[h] = std::fma(a, wk[h], out[h]);
  }
}

// tanh of n floats, every element through the same code (lanes::Tanh8, as
// ModuleGroup; the tail zero-padded), so an element's bits do not depend on
// its position in the batch.
void TanhRow(float* v, int n) {
  for (int i = 0; i < n; i += lanes::kLanes) {
    const int len = std::min(lanes::kLanes, n - i);
    float p[lanes::kLanes] = {};
    std::memcpy(p, v + i, sizeof(float) * size_t(len));
    lanes::Tanh8(p);
    std::memcpy(v + i, p, sizeof(float) * size_t(len));
  }
}

}  // namespace

CompiledModule::CompiledModule(const Module& m) {
  const Mdn& mdn = m.inverse;
  const Mlp& mlp = m.forward;
  const std::string name = m.key.Label();
  if (mdn.outputs() != kNumAngles) Fail("module {}: inverse MDN has {} outputs, expected {}", name, mdn.outputs(), kNumAngles);
  const auto& sizes = mlp.layer_sizes();
  if (sizes.size() != 3 || sizes.front() != kNumAngles || sizes.back() != mdn.inputs())
    Fail("module {}: forward MLP must be {} -> L -> {} (the MDN's inputs)", name, kNumAngles, mdn.inputs());
  if (mdn.input_standardizer().mean.size() != mdn.inputs() || mlp.input_standardizer().mean.size() != kNumAngles)
    Fail("module {}: networks are not trained (standardizers missing)", name);
  dims_ = mdn.inputs();
  hidden_ = mdn.hidden();
  kernels_ = mdn.kernels();
  forward_hidden_ = sizes[1];

  // Inverse model: first layer folds the input standardisation.
  const int rows = kernels_ * (2 + kNumAngles);
  const double* w = mdn.parameters().data();
  FoldLayer(w, dims_, hidden_, &mdn.input_standardizer().mean, &mdn.input_standardizer().scale, &w1_, &b1_);
  w += hidden_ * (dims_ + 1);
  RowMatrixF out_w;
  Eigen::RowVectorXf out_b;
  FoldLayer(w, hidden_, rows, nullptr, nullptr, &out_w, &out_b);
  // Only the mixing logits and the means are needed (the MDN's layout is
  // MdnShape's); the means get the target de-standardisation t = mean +
  // scale * z folded in.
  const MdnShape shape{kernels_, kNumAngles, mdn.sigma_floor()};
  wl_ = out_w.middleCols(shape.logit_row(0), kernels_);
  bl_ = out_b.segment(shape.logit_row(0), kernels_);
  wm_ = out_w.middleCols(shape.mean_row(0), kernels_ * kNumAngles);
  bm_ = out_b.segment(shape.mean_row(0), kernels_ * kNumAngles);
  const Eigen::RowVectorXf tm = mdn.target_standardizer().mean.cast<float>();
  const Eigen::RowVectorXf ts = mdn.target_standardizer().scale.cast<float>();
  for (int k = 0; k < kernels_; ++k) {
    auto cols = wm_.middleCols(k * kNumAngles, kNumAngles);
    cols = cols.array().rowwise() * ts.array();
    auto b = bm_.segment(k * kNumAngles, kNumAngles);
    b = (b.array() * ts.array() + tm.array()).matrix();
  }
  // The linear skip path t += (x - x_mean) W + t_mean: W as is, its offset
  // folded into every kernel's mean bias.
  if (!m.skip.empty()) {
    if (m.skip.inputs() != dims_ || m.skip.outputs() != kNumAngles)
      Fail("module {}: skip path is {} -> {}, expected {} -> {}", name, m.skip.inputs(), m.skip.outputs(), dims_,
           kNumAngles);
    skip_ = m.skip.w.cast<float>();
    if (m.pose_min.size() == kNumAngles) {
      pose_min_ = m.pose_min.cast<float>();
      pose_max_ = m.pose_max.cast<float>();
    }
    const Eigen::RowVectorXf offset = (m.skip.t_mean - m.skip.x_mean * m.skip.w).cast<float>();
    for (int k = 0; k < kernels_; ++k) bm_.segment(k * kNumAngles, kNumAngles) += offset;
  }

  // Forward model: fold the pose standardisation into layer 1 and the feature
  // de-standardisation into layer 2.
  const double* f = mlp.parameters().data();
  FoldLayer(f, kNumAngles, forward_hidden_, &mlp.input_standardizer().mean, &mlp.input_standardizer().scale, &f1_, &c1_);
  f += forward_hidden_ * (kNumAngles + 1);
  FoldLayer(f, forward_hidden_, dims_, nullptr, nullptr, &f2_, &c2_);
  const Eigen::RowVectorXf xm = mlp.target_standardizer().mean.cast<float>();
  const Eigen::RowVectorXf xs = mlp.target_standardizer().scale.cast<float>();
  f2_ = f2_.array().rowwise() * xs.array();
  c2_ = (c2_.array() * xs.array() + xm.array()).matrix();
}

void CompiledModule::Evaluate(const float* features, int n, float* poses, int pose_stride, float* errors,
                              int error_stride, ModuleScratch& s) const {
  // Sample by sample with a fixed order of operations: a sample's bytes do
  // not depend on the batch it came in, the thread count or the memory it
  // lies in (README: an estimate does not depend on batch size).
  s.hidden.resize(1, hidden_);
  s.logits.resize(1, kernels_);
  s.forward_hidden.resize(1, forward_hidden_);
  s.expected.resize(1, dims_);
  float* h = s.hidden.data();
  float* logits = s.logits.data();
  float* fh = s.forward_hidden.data();
  float* y = s.expected.data();
  for (int i = 0; i < n; ++i) {
    const float* x = features + size_t(i) * dims_;
    DenseRow(x, dims_, w1_, b1_, h);
    TanhRow(h, hidden_);
    DenseRow(h, hidden_, wl_, bl_, logits);
    const int best = MostProbableKernel(logits, kernels_);  // the rule of the double MDN
    // The mean of that kernel only: columns best*16 .. best*16+15 of wm_.
    float* t = poses + size_t(i) * pose_stride;
    const int c0 = best * kNumAngles;
    for (int a = 0; a < kNumAngles; ++a) t[a] = bm_[c0 + a];
    for (int u = 0; u < hidden_; ++u) {
      const float hu = h[u];
      const float* wu = wm_.data() + size_t(u) * wm_.cols() + c0;
      for (int a = 0; a < kNumAngles; ++a) t[a] = std::fma(hu, wu[a], t[a]);
    }
    for (int d = 0; d < int(skip_.rows()); ++d) {
      const float xd = x[d];
      const float* sd = skip_.data() + size_t(d) * kNumAngles;
      for (int a = 0; a < kNumAngles; ++a) t[a] = std::fma(xd, sd[a], t[a]);
    }
    if (pose_min_.size())
      for (int a = 0; a < kNumAngles; ++a) t[a] = std::min(std::max(t[a], pose_min_[a]), pose_max_[a]);
    DenseRow(t, kNumAngles, f1_, c1_, fh);
    TanhRow(fh, forward_hidden_);
    DenseRow(fh, forward_hidden_, f2_, c2_, y);
    float e = 0;  // sequential: no reduction tree that could depend on alignment
    for (int d = 0; d < dims_; ++d) {
      const float r = x[d] - y[d];
      e = std::fma(r, r, e);
    }
    errors[size_t(i) * error_stride] = e;
  }
}

}  // namespace grasptune
