#include "nn/mdn.h"

#include <cmath>

#include "nn/gmm.h"
#include "nn/mdn_core.h"
#include "nn/mlp_core.h"
#include "nn/random.h"
#include "util/error.h"

namespace grasptune {
namespace {

constexpr int kGmmIterations = 10;
// Output weights start small so that, at first, every input sees about the
// mixture fitted to the targets (the biases) and training refines it.
constexpr double kOutputWeightScale = 0.1;

}  // namespace

Mdn::Mdn(int inputs, int hidden, int kernels, int outputs)
    : inputs_(inputs), hidden_(hidden), kernels_(kernels), outputs_(outputs) {
  if (inputs < 1 || hidden < 1 || kernels < 1 || outputs < 1)
    Fail("MDN sizes must be positive (inputs {}, hidden {}, kernels {}, outputs {})", inputs, hidden,
         kernels, outputs);
  if (int64_t(kernels) * (2 + int64_t(outputs)) > kMaxMlpParameters)
    Fail("MDN with {} kernels of {} outputs has too many output units", kernels, outputs);
  w_ = Eigen::VectorXd::Zero(num_parameters());
}

void Mdn::set_sigma_floor(double floor) {
  if (!(floor >= 0 && floor < 1e6)) Fail("MDN sigma floor must be in [0, 1e6) (got {})", floor);
  sigma_floor_ = floor;
}

int Mdn::num_parameters() const {
  return MlpParameterCount({inputs_, hidden_, kernels_ * (2 + outputs_)});
}

void Mdn::Init(const Eigen::MatrixXd& standardized_targets, std::mt19937_64& rng) {
  if (standardized_targets.cols() != outputs_)
    Fail("MDN init: targets have {} columns, the network has {} outputs", standardized_targets.cols(), outputs_);
  const int m = kernels_ * (2 + outputs_);
  w_.resize(num_parameters());
  MlpInitWeights({inputs_, hidden_, m}, w_.data(), rng);
  double* w2 = w_.data() + hidden_ * (inputs_ + 1);
  for (int i = 0; i < m * hidden_; ++i) w2[i] *= kOutputWeightScale;
  double* b2 = w2 + m * hidden_;
  const MdnShape shape{kernels_, outputs_, sigma_floor_};
  SphericalGmm g = FitSphericalGmm(standardized_targets, kernels_, kGmmIterations, rng);
  for (int j = 0; j < kernels_; ++j) {
    b2[shape.logit_row(j)] = std::log(g.priors[j]);
    const double width = std::sqrt(g.variances[j]);
    // Invert sigma = floor + exp(a); a kernel narrower than twice the floor
    // starts at twice the floor.
    b2[shape.width_row(j)] = std::log(std::max(width - sigma_floor_, sigma_floor_));
    for (int d = 0; d < outputs_; ++d) b2[shape.mean_row(j) + d] = g.centres(j, d);
  }
}

namespace {

MdnShape ShapeOf(const Mdn& m) { return {m.kernels(), m.outputs(), m.sigma_floor()}; }

Eigen::MatrixXd Activations(const Mdn& mdn, const Eigen::MatrixXd& x) {
  if (mdn.kernels() == 0) Fail("MDN: predicting with an empty (untrained) network");
  if (x.cols() != mdn.inputs())
    Fail("MDN: inputs have {} columns, the network expects {}", x.cols(), mdn.inputs());
  if (mdn.input_standardizer().mean.size() != mdn.inputs() ||
      mdn.target_standardizer().mean.size() != mdn.outputs())
    Fail("MDN: standardizers are not fitted (train or load the network first)");
  MlpActivations act;
  Eigen::MatrixXd z = mdn.input_standardizer().Apply(x).transpose();
  MdnForward(mdn.inputs(), mdn.hidden(), ShapeOf(mdn), mdn.parameters().data(), z, &act);
  return std::move(act.output);
}

}  // namespace

Mixture Mdn::PredictMixture(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd y = Activations(*this, x);
  Mixture mix;
  mix.priors = MdnPriors(ShapeOf(*this), y).transpose();
  mix.sigmas = MdnSigmas(ShapeOf(*this), y).transpose();
  for (int j = 0; j < kernels_; ++j)
    mix.means.push_back(out_.Invert(y.middleRows(ShapeOf(*this).mean_row(j), outputs_).transpose()));
  return mix;
}

Eigen::MatrixXd Mdn::PredictMostProbable(const Eigen::MatrixXd& x) const {
  return out_.Invert(MdnMostProbableMeans(ShapeOf(*this), Activations(*this, x)).transpose());
}

Eigen::MatrixXd Mdn::PredictHighestPeak(const Eigen::MatrixXd& x) const {
  const Mixture mix = PredictMixture(x);
  Eigen::MatrixXd t(x.rows(), outputs_);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    int best = 0;
    double best_score = -INFINITY;
    for (int j = 0; j < kernels_; ++j) {
      // log(prior / sigma^c); ties keep the lower index, as the largest prior does.
      const double score = std::log(mix.priors(i, j)) - double(outputs_) * std::log(mix.sigmas(i, j));
      if (score > best_score) {
        best_score = score;
        best = j;
      }
    }
    t.row(i) = mix.means[size_t(best)].row(i);
  }
  return t;
}

double Mdn::MeanNegLogLikelihood(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) const {
  if (x.rows() != t.rows()) Fail("MDN likelihood: {} input rows but {} target rows", x.rows(), t.rows());
  if (x.rows() == 0) Fail("MDN likelihood: no samples");
  if (t.cols() != outputs_) Fail("MDN likelihood: targets have {} columns, the network has {} outputs", t.cols(), outputs_);
  Eigen::MatrixXd y = Activations(*this, x);
  return MdnOutputLoss(ShapeOf(*this), y, out_.Apply(t).transpose(), nullptr) / double(x.rows());
}

void Mdn::Save(ArchiveWriter& out) const {
  ArchiveWriter c("mdn");
  c.I64("inputs", inputs_);
  c.I64("hidden", hidden_);
  c.I64("kernels", kernels_);
  c.I64("outputs", outputs_);
  c.F64("sigma_floor", sigma_floor_);
  c.VectorD("weights", w_);
  in_.Save(c, "input");
  out_.Save(c, "target");
  out.Child("mdn", c);
}

Mdn Mdn::Load(ArchiveReader& in) {
  ArchiveReader c = in.Child("mdn", "mdn");
  int64_t sizes[4];
  const char* names[4] = {"inputs", "hidden", "kernels", "outputs"};
  for (int i = 0; i < 4; ++i) {
    sizes[i] = c.I64(names[i]);
    if (sizes[i] < 1 || sizes[i] > 1000000) Fail("model file '{}': invalid MDN {} ({})", c.source(), names[i], sizes[i]);
  }
  const double sigma_floor = c.F64("sigma_floor");
  if (!(sigma_floor >= 0 && sigma_floor < 1e6)) Fail("model file '{}': invalid MDN sigma floor", c.source());
  // Count in 64 bits and compare with the stored weights before anything of
  // that size is allocated (sizes up to 1e6 each would overflow an int).
  const int64_t rows = sizes[2] * (2 + sizes[3]);
  int count = 0;
  try {
    if (rows > kMaxMlpParameters) Fail("{} output units", rows);
    count = MlpParameterCount({int(sizes[0]), int(sizes[1]), int(rows)});
  } catch (const Error& e) {
    Fail("model file '{}': invalid MDN sizes ({})", c.source(), e.what());
  }
  Eigen::VectorXd w = c.VectorD("weights");
  if (w.size() != count)
    Fail("model file '{}': MDN has {} weights, its sizes need {}", c.source(), w.size(), count);
  if (!w.allFinite()) Fail("model file '{}': MDN weights are not finite", c.source());
  Mdn m(static_cast<int>(sizes[0]), static_cast<int>(sizes[1]), static_cast<int>(sizes[2]),
        static_cast<int>(sizes[3]));
  m.sigma_floor_ = sigma_floor;
  m.w_ = std::move(w);
  m.in_.Load(c, "input");
  m.out_.Load(c, "target");
  if (m.in_.mean.size() != m.inputs_ || m.out_.mean.size() != m.outputs_)
    Fail("model file '{}': MDN standardizers do not match its sizes", c.source());
  return m;
}

}  // namespace grasptune
