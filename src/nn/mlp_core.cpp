#include "nn/mlp_core.h"

#include <cmath>
#include <cstdint>

#include "nn/random.h"
#include "util/error.h"

namespace grasptune {

using ConstMap = Eigen::Map<const Eigen::MatrixXd>;
using Map = Eigen::Map<Eigen::MatrixXd>;

int MlpParameterCount(const std::vector<int>& sizes) {
  // 64-bit sums: each term is below 2^62 and the total is checked after every
  // layer, so no size (a crafted model file) can overflow.
  int64_t n = 0;
  for (size_t l = 0; l + 1 < sizes.size(); ++l) {
    if (sizes[l] < 1 || sizes[l + 1] < 1)
      Fail("network layer sizes must be positive (got {} -> {})", sizes[l], sizes[l + 1]);
    n += int64_t(sizes[l + 1]) * (int64_t(sizes[l]) + 1);
    if (n > kMaxMlpParameters)
      Fail("a network with these layer sizes has more than {} parameters (layer {}: {} -> {})",
           kMaxMlpParameters, l, sizes[l], sizes[l + 1]);
  }
  return int(n);
}

void TanhInPlace(Eigen::MatrixXd& a) {
  // Eigen's tanh of a double is the scalar std::tanh (13 ns each here, more
  // than all the products of a forward MLP pass), its exp is vectorised:
  // tanh(x) = 1 - 2 / (exp(2x) + 1), within 4e-16 of tanh absolutely, exactly
  // 0 at 0, +-1 in the tails (exp clamps, no overflow), NaN for NaN.
  a = (1.0 - 2.0 / ((2.0 * a.array()).exp() + 1.0)).matrix();
}

void MlpForward(const std::vector<int>& sizes, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& x,
                MlpActivations* act) {
  const int layers = int(sizes.size()) - 1;
  act->hidden.resize(layers - 1);
  for (int l = 0; l < layers; ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    ConstMap W(w, out, in);
    Eigen::Map<const Eigen::VectorXd> b(w + out * in, out);
    w += out * (in + 1);
    Eigen::MatrixXd& a = l + 1 < layers ? act->hidden[l] : act->output;
    if (l == 0) {
      a.noalias() = W * x;
    } else {
      a.noalias() = W * act->hidden[l - 1];
    }
    a.colwise() += b;
    if (l + 1 < layers) TanhInPlace(a);
  }
}

void MlpBackward(const std::vector<int>& sizes, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& x,
                 const MlpActivations& act, const Eigen::MatrixXd& d_output, Eigen::VectorXd* grad) {
  const int layers = int(sizes.size()) - 1;
  grad->resize(MlpParameterCount(sizes));
  std::vector<int> offset(layers);
  for (int l = 0, off = 0; l < layers; ++l) {
    offset[l] = off;
    off += sizes[l + 1] * (sizes[l] + 1);
  }
  // Thread-local scratch: repeated evaluations reuse the same memory instead
  // of growing and trimming the heap on every call. The output layer's delta
  // is d_output itself, read in place: swapping it with the scratch (as
  // before) handed the caller a buffer of another size on every call, which
  // both then reallocated.
  thread_local Eigen::MatrixXd scratch, below;
  const Eigen::MatrixXd* delta = &d_output;
  for (int l = layers - 1; l >= 0; --l) {
    const int in = sizes[l], out = sizes[l + 1];
    Map gW(grad->data() + offset[l], out, in);
    Eigen::Map<Eigen::VectorXd> gb(grad->data() + offset[l] + out * in, out);
    if (l == 0) {
      gW.noalias() = *delta * x.transpose();
    } else {
      gW.noalias() = *delta * act.hidden[l - 1].transpose();
    }
    gb = delta->rowwise().sum();
    if (l > 0) {
      ConstMap W(w + offset[l], out, in);
      below.noalias() = W.transpose() * *delta;
      // tanh' = 1 - tanh^2
      scratch = below.array() * (1.0 - act.hidden[l - 1].array().square());
      delta = &scratch;
    }
  }
}

void MlpInitWeights(const std::vector<int>& sizes, double* w, std::mt19937_64& rng) {
  for (size_t l = 0; l + 1 < sizes.size(); ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    const double a = std::sqrt(3.0 / in);
    for (int i = 0; i < out * in; ++i) *w++ = Uniform(rng, -a, a);
    // Hidden biases spread the tanh knees over the input range; output
    // biases start at the target mean (zero after standardisation).
    const bool hidden = l + 2 < sizes.size();
    for (int i = 0; i < out; ++i) *w++ = hidden ? Uniform(rng, -1.0, 1.0) : 0.0;
  }
}

Eigen::VectorXd MlpWeightMask(const std::vector<int>& sizes) {
  Eigen::VectorXd mask(MlpParameterCount(sizes));
  for (size_t l = 0, off = 0; l + 1 < sizes.size(); ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    mask.segment(off, out * in).setOnes();
    mask.segment(off + out * in, out).setZero();
    off += out * (in + 1);
  }
  return mask;
}

}  // namespace grasptune
