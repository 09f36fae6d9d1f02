#include "bank/compiled_module.h"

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

// tanh over the whole contiguous block: with the bias broadcast in the same
// expression Eigen evaluates it coefficient by coefficient, not in packets.
void TanhInPlace(RowMatrixF& m) {
  Eigen::Map<Eigen::ArrayXf> a(m.data(), m.size());
  a = a.tanh();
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
  // Only the mixing logits (rows 0..K) and the means (rows 2K..) are needed;
  // the means get the target de-standardisation t = mean + scale * z folded in.
  wl_ = out_w.leftCols(kernels_);
  bl_ = out_b.head(kernels_);
  wm_ = out_w.rightCols(kernels_ * kNumAngles);
  bm_ = out_b.tail(kernels_ * kNumAngles);
  const Eigen::RowVectorXf tm = mdn.target_standardizer().mean.cast<float>();
  const Eigen::RowVectorXf ts = mdn.target_standardizer().scale.cast<float>();
  for (int k = 0; k < kernels_; ++k) {
    auto cols = wm_.middleCols(k * kNumAngles, kNumAngles);
    cols = cols.array().rowwise() * ts.array();
    auto b = bm_.segment(k * kNumAngles, kNumAngles);
    b = (b.array() * ts.array() + tm.array()).matrix();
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
  using Stride = Eigen::OuterStride<>;
  Eigen::Map<const RowMatrixF> x(features, n, dims_);
  s.hidden.resize(n, hidden_);
  s.hidden.noalias() = x * w1_;
  s.hidden.rowwise() += b1_;
  TanhInPlace(s.hidden);
  s.logits.resize(n, kernels_);
  s.logits.noalias() = s.hidden * wl_;
  s.logits.rowwise() += bl_;
  Eigen::Map<RowMatrixF, 0, Stride> t(poses, n, kNumAngles, Stride(pose_stride));
  for (int i = 0; i < n; ++i) {
    Eigen::Index best;
    s.logits.row(i).maxCoeff(&best);  // largest logit = largest mixing coefficient
    const int c0 = int(best) * kNumAngles;
    Eigen::Matrix<float, 1, kNumAngles> acc = bm_.segment<kNumAngles>(c0);
    for (int h = 0; h < hidden_; ++h) acc += s.hidden(i, h) * wm_.row(h).segment<kNumAngles>(c0);
    t.row(i) = acc;
  }
  s.forward_hidden.resize(n, forward_hidden_);
  s.forward_hidden.noalias() = t * f1_;
  s.forward_hidden.rowwise() += c1_;
  TanhInPlace(s.forward_hidden);
  s.expected.resize(n, dims_);
  s.expected.noalias() = s.forward_hidden * f2_;
  s.expected.rowwise() += c2_;
  for (int i = 0; i < n; ++i) errors[size_t(i) * error_stride] = (x.row(i) - s.expected.row(i)).squaredNorm();
}

}  // namespace grasptune
