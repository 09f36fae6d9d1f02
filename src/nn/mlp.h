#pragma once
// Multilayer perceptron: tanh hidden layers, linear outputs, sum-of-squares
// loss. Inputs and targets are standardised inside the model.
//
// Parameter layout (one flat vector): for each layer l = 0..L-1 with sizes
// s_l -> s_{l+1}: W_l (s_{l+1} x s_l, column-major), then b_l (s_{l+1}).
// Evaluation treats samples as columns: a_{l+1} = W_l z_l + b_l over the batch.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "nn/function.h"
#include "nn/optimizer.h"
#include "nn/standardizer.h"

namespace grasptune {

class Mlp {
 public:
  Mlp() = default;
  explicit Mlp(std::vector<int> layer_sizes);  // e.g. {16, 9, 30}
  const std::vector<int>& layer_sizes() const { return sizes_; }
  int num_parameters() const;
  Eigen::VectorXd& parameters() { return w_; }
  const Eigen::VectorXd& parameters() const { return w_; }
  // Scaled uniform: W ~ U(-sqrt(3/fan_in), +sqrt(3/fan_in)), hidden biases
  // U(-1, 1), output biases 0.
  void InitRandom(std::mt19937_64& rng);
  // Raw inputs (N x in) -> raw outputs (N x out), standardisation applied.
  Eigen::MatrixXd Predict(const Eigen::MatrixXd& x) const;
  Standardizer& input_standardizer() { return in_; }
  Standardizer& target_standardizer() { return out_; }
  const Standardizer& input_standardizer() const { return in_; }
  const Standardizer& target_standardizer() const { return out_; }
  void Save(ArchiveWriter& out) const;
  static Mlp Load(ArchiveReader& in);

 private:
  std::vector<int> sizes_;
  Eigen::VectorXd w_;
  Standardizer in_, out_;
};

// Sum-of-squares loss of an MLP over standardised data (0.5 * sum ||y - t||^2).
class MlpLoss : public DifferentiableFunction {
 public:
  // x, t are already standardised (use the model's standardizers).
  // The loss copies the network's layer sizes; it keeps no reference to it.
  MlpLoss(const Mlp& model, Eigen::MatrixXd x, Eigen::MatrixXd t);
  int num_parameters() const override { return num_parameters_; }
  double Evaluate(const Eigen::VectorXd& w) const override;
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override;
  int num_samples() const override { return int(x_.cols()); }
  int num_batches(int batch_size) const override;
  double EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order, int batch,
                                   int batch_size, Eigen::VectorXd* g) const override;

 private:
  std::vector<int> sizes_;
  int num_parameters_ = 0;
  Eigen::MatrixXd x_, t_;
};

struct TrainOptions {
  OptimizerType optimizer = OptimizerType::kRprop;
  OptimizerOptions optimizer_options;
  int restarts = 1;  // random restarts; the best validation loss wins
  unsigned long long seed = 1;
  // Gaussian prior on the connection weights (biases stay free): alpha/2 ||w||^2
  // is added to the summed training loss, as Netlab's `alpha`. Validation
  // losses never include it.
  double weight_decay = 0;
  // MDN only: floor of the kernel widths in standardised target units.
  double sigma_floor = 1e-3;
  // MDN only: early stopping (and the choice among restarts) watches the mean
  // squared error of the estimate (the mean of the most probable kernel) on
  // the validation set instead of its negative log-likelihood.
  bool validate_estimate = false;
  // One scale for every input column (the root mean variance) instead of one
  // per column: the relative sizes of the inputs survive standardisation.
  bool shared_input_scale = false;
  bool IsValid(std::string* error) const;
};

// Fits standardizers on (x, t), initialises from seed, trains with early
// stopping on (x_val, t_val) when given (non-empty). Raw (unstandardised) data.
TrainingSummary TrainMlp(Mlp& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                         const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                         const TrainOptions& options);
// Mean sum-of-squares error per sample on raw data (in raw target units).
double MlpMeanSquaredError(const Mlp& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t);

}  // namespace grasptune
