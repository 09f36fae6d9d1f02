#pragma once
// Mixture Density Network (Bishop 1994): a two-layer tanh MLP whose outputs
// parametrise K spherical Gaussian kernels over Ndof targets. Mixing
// coefficients by softmax, widths by exp (with a floor), means linear.
//
// Parameter layout: W1 (H x in, column-major), b1 (H), W2 (M x H,
// column-major), b2 (M) with M = K (2 + Ndof). Output row j < K is the mixing
// logit of kernel j; row K + j is a_j with width sigma_j = sigma_floor +
// exp(a_j); rows 2K + j Ndof + d are the mean of kernel j in dof d. Means and
// widths live in standardised target space, where the kernels are spherical.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "nn/function.h"
#include "nn/mlp.h"  // TrainOptions
#include "nn/standardizer.h"

namespace grasptune {

struct Mixture {
  Eigen::MatrixXd priors;               // N x K, rows sum to 1
  // N x K widths in standardised target units (the kernels are spherical
  // there); the raw standard deviation in dof d is sigma * target scale[d].
  Eigen::MatrixXd sigmas;
  std::vector<Eigen::MatrixXd> means;   // K matrices N x Ndof, raw target units
};

class Mdn {
 public:
  Mdn() = default;
  Mdn(int inputs, int hidden, int kernels, int outputs);
  int inputs() const { return inputs_; }
  int hidden() const { return hidden_; }
  int kernels() const { return kernels_; }
  int outputs() const { return outputs_; }
  int num_parameters() const;
  Eigen::VectorXd& parameters() { return w_; }
  const Eigen::VectorXd& parameters() const { return w_; }
  // Random first layer; small output weights; output biases from a spherical
  // Gaussian mixture (k-means++ then 10 EM steps) fitted to the standardised
  // targets, as Netlab does: logits = log priors, widths and means = the GMM's.
  void Init(const Eigen::MatrixXd& standardized_targets, std::mt19937_64& rng);
  // Raw inputs (N x inputs) -> the mean of the most probable kernel (N x outputs).
  Eigen::MatrixXd PredictMostProbable(const Eigen::MatrixXd& x) const;
  // Raw inputs -> the mean of the kernel with the largest prior / sigma^c
  // (c = outputs): Bishop 1994, eq. 48, the kernel of highest density at its
  // own centre, which for spherical kernels of different widths need not be
  // the kernel of largest prior.
  Eigen::MatrixXd PredictHighestPeak(const Eigen::MatrixXd& x) const;
  Mixture PredictMixture(const Eigen::MatrixXd& x) const;
  // Mean negative log-likelihood per sample on raw data (in standardised target space).
  double MeanNegLogLikelihood(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) const;
  Standardizer& input_standardizer() { return in_; }
  Standardizer& target_standardizer() { return out_; }
  const Standardizer& input_standardizer() const { return in_; }
  const Standardizer& target_standardizer() const { return out_; }
  double sigma_floor() const { return sigma_floor_; }
  // Throws Error unless 0 <= floor < 1e6 (standardised target units).
  void set_sigma_floor(double floor);
  void Save(ArchiveWriter& out) const;
  static Mdn Load(ArchiveReader& in);

 private:
  int inputs_ = 0, hidden_ = 0, kernels_ = 0, outputs_ = 0;
  double sigma_floor_ = 1e-3;
  Eigen::VectorXd w_;
  Standardizer in_, out_;
};

// The network's sizes as a loss needs them: the losses copy these from the
// network they are built for and keep no reference to it.
struct MdnSizes {
  int inputs = 0, hidden = 0, kernels = 0, outputs = 0;
  double sigma_floor = 0;
  static MdnSizes Of(const Mdn& m) { return {m.inputs(), m.hidden(), m.kernels(), m.outputs(), m.sigma_floor()}; }
};

// Negative log-likelihood (summed) over standardised data, with log-sum-exp.
class MdnLoss : public DifferentiableFunction {
 public:
  MdnLoss(const Mdn& model, Eigen::MatrixXd x, Eigen::MatrixXd t);
  int num_parameters() const override { return num_parameters_; }
  double Evaluate(const Eigen::VectorXd& w) const override;
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override;
  int num_samples() const override { return int(x_.cols()); }
  int num_batches(int batch_size) const override;
  double EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order, int batch,
                                   int batch_size, Eigen::VectorXd* g) const override;

 private:
  MdnSizes sizes_;
  int num_parameters_ = 0;
  Eigen::MatrixXd x_, t_;
};

// Validation score for early stopping on the estimate itself: the mean over
// samples of the squared error, in raw target units, of the mean of the most
// probable kernel (the score the bank's grid selection uses). x standardised,
// t standardised; the model's target scale converts back. Not
// differentiable: only Evaluate may be called.
class MdnEstimateError : public DifferentiableFunction {
 public:
  MdnEstimateError(const Mdn& model, Eigen::MatrixXd x, Eigen::MatrixXd t);
  int num_parameters() const override { return num_parameters_; }
  double Evaluate(const Eigen::VectorXd& w) const override;
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override;

 private:
  MdnSizes sizes_;
  int num_parameters_ = 0;
  Eigen::VectorXd target_scale_;  // the model's, at construction
  Eigen::MatrixXd x_, t_;         // samples as columns, standardised
};

// Sets the model's sigma floor from options, fits the standardizers, trains
// from the GMM initialisation with options.restarts restarts; with validation
// data, w ends at the best validation point (NLL, or the estimate's error
// when options.validate_estimate).
TrainingSummary TrainMdn(Mdn& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                         const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                         const TrainOptions& options);

}  // namespace grasptune
