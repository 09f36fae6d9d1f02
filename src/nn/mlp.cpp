#include "nn/mlp.h"

#include "nn/mlp_core.h"
#include "util/error.h"

namespace grasptune {

Mlp::Mlp(std::vector<int> layer_sizes) : sizes_(std::move(layer_sizes)) {
  if (sizes_.size() < 2) Fail("an MLP needs at least an input and an output layer (got {} sizes)", sizes_.size());
  for (int s : sizes_)
    if (s < 1) Fail("MLP layer sizes must be positive (got {})", s);
  w_ = Eigen::VectorXd::Zero(MlpParameterCount(sizes_));
}

int Mlp::num_parameters() const { return MlpParameterCount(sizes_); }

void Mlp::InitRandom(std::mt19937_64& rng) {
  w_.resize(num_parameters());
  MlpInitWeights(sizes_, w_.data(), rng);
}

Eigen::MatrixXd Mlp::Predict(const Eigen::MatrixXd& x) const {
  if (sizes_.empty()) Fail("MLP: predicting with an empty (untrained) network");
  if (x.cols() != sizes_.front())
    Fail("MLP: inputs have {} columns, the network expects {}", x.cols(), sizes_.front());
  if (in_.mean.size() != sizes_.front() || out_.mean.size() != sizes_.back())
    Fail("MLP: standardizers are not fitted (train or load the network first)");
  Eigen::MatrixXd z = in_.Apply(x).transpose();
  MlpActivations act;
  MlpForward(sizes_, w_.data(), z, &act);
  return out_.Invert(act.output.transpose());
}

void Mlp::Save(ArchiveWriter& out) const {
  ArchiveWriter c("mlp");
  Eigen::VectorXd sizes(sizes_.size());
  for (size_t i = 0; i < sizes_.size(); ++i) sizes[i] = sizes_[i];
  c.VectorD("sizes", sizes);
  c.VectorD("weights", w_);
  in_.Save(c, "input");
  out_.Save(c, "target");
  out.Child("mlp", c);
}

Mlp Mlp::Load(ArchiveReader& in) {
  ArchiveReader c = in.Child("mlp", "mlp");
  Eigen::VectorXd sizes = c.VectorD("sizes");
  std::vector<int> s;
  for (int i = 0; i < sizes.size(); ++i) {
    if (!(sizes[i] >= 1 && sizes[i] <= 1e7)) Fail("model file '{}': invalid MLP layer size", c.source());
    s.push_back(int(sizes[i]));
  }
  if (s.size() < 2) Fail("model file '{}': an MLP needs at least two layer sizes (got {})", c.source(), s.size());
  // Count (64-bit, limited) and compare with the stored weights before
  // anything of that size is allocated.
  int count = 0;
  try {
    count = MlpParameterCount(s);
  } catch (const Error& e) {
    Fail("model file '{}': invalid MLP ({})", c.source(), e.what());
  }
  Eigen::VectorXd w = c.VectorD("weights");
  if (w.size() != count)
    Fail("model file '{}': MLP has {} weights, its layers need {}", c.source(), w.size(), count);
  Mlp m(s);
  m.w_ = std::move(w);
  if (!m.w_.allFinite()) Fail("model file '{}': MLP weights are not finite", c.source());
  m.in_.Load(c, "input");
  m.out_.Load(c, "target");
  if (m.in_.mean.size() != s.front() || m.out_.mean.size() != s.back())
    Fail("model file '{}': MLP standardizers do not match its layers", c.source());
  return m;
}

double MlpMeanSquaredError(const Mlp& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  if (x.rows() != t.rows()) Fail("MLP error: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.rows() == 0) Fail("MLP error: no samples");
  return (model.Predict(x) - t).rowwise().squaredNorm().mean();
}

}  // namespace grasptune
