#pragma once
// The paper's feature extractor: a linear autoassociative network (Bishop
// 1995, sec. 8.6) with P inputs, D linear hidden units and P linear outputs,
// trained by back-propagation of the sum-of-squares reconstruction error.
// Its hidden layer spans the same subspace as PCA's first D components.
//
// Inputs are centred by the training mean (stored with the model) instead of
// learning output biases: same minimum, better conditioned.
// Parameter layout: W1 (D x P, column-major, the encoder), then W2 (P x D,
// column-major, the decoder). features = W1 (x - mean), x' = W2 f + mean.
#include "features/feature_extractor.h"
#include "nn/function.h"
#include "nn/optimizer.h"

namespace grasptune {

struct AutoassociativeOptions {
  OptimizerType optimizer = OptimizerType::kScg;
  OptimizerOptions optimizer_options = DefaultOptimizerOptions();
  static OptimizerOptions DefaultOptimizerOptions() {
    OptimizerOptions o;
    o.max_iterations = 1000;
    o.patience = 0;
    o.function_tolerance = 1e-10;
    return o;
  }
};

// 0.5 sum_n ||W2 W1 xc_n - xc_n||^2 over centred images, evaluated in double
// over fixed blocks of rows (same bytes whatever the thread count).
class AutoassociativeLoss : public DifferentiableFunction {
 public:
  // images and mean must outlive the loss.
  AutoassociativeLoss(const Eigen::Ref<const RowMatrixXf>& images, const Eigen::VectorXf& mean, int components);
  int num_parameters() const override { return 2 * components_ * int(images_.cols()); }
  double Evaluate(const Eigen::VectorXd& w) const override { return Compute(w, nullptr); }
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override {
    return Compute(w, g);
  }

 private:
  double Compute(const Eigen::VectorXd& w, Eigen::VectorXd* g) const;
  Eigen::Ref<const RowMatrixXf> images_;
  const Eigen::VectorXf& mean_;
  int components_;
};

class Autoassociative : public FeatureExtractor {
 public:
  explicit Autoassociative(int components = 30, AutoassociativeOptions options = {})
      : components_(components), options_(std::move(options)) {}
  std::string name() const override { return "autoassociative"; }
  int input_dim() const override { return static_cast<int>(mean_.size()); }
  int output_dim() const override { return components_; }
  // Random start from rng, then the configured optimizer; summary() reports it.
  void Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) override;
  using FeatureExtractor::Transform;  // keep the allocating overload visible
  void Transform(const Eigen::Ref<const RowMatrixXf>& images,
                 Eigen::Ref<RowMatrixXf> features) const override;
  RowMatrixXf Reconstruct(const Eigen::Ref<const RowMatrixXf>& features) const;  // N x P
  void Save(ArchiveWriter& out) const override;
  static std::unique_ptr<Autoassociative> Load(ArchiveReader& in);

  const Eigen::VectorXf& mean() const { return mean_; }
  const RowMatrixXf& encoder() const { return encoder_; }  // D x P (W1)
  const RowMatrixXf& decoder() const { return decoder_; }  // P x D (W2)
  const TrainingSummary& summary() const { return summary_; }

 private:
  int components_;
  AutoassociativeOptions options_;
  Eigen::VectorXf mean_;
  RowMatrixXf encoder_, decoder_;
  Eigen::VectorXf projected_mean_;  // encoder * mean
  TrainingSummary summary_;
};

}  // namespace grasptune
