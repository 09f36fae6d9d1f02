#pragma once
// What TrainMlp and TrainMdn share: input checks and random restarts.
#include <functional>
#include <random>
#include <string>

#include "nn/mlp.h"

namespace grasptune {

// Throws Error naming `what` unless x (N x inputs) and t (N x outputs) are
// finite, non-empty (or empty when allow_empty) and of matching sizes.
void CheckTrainingData(const std::string& what, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                       int inputs, int outputs, bool allow_empty);

// f plus alpha/2 * sum_i mask_i w_i^2 (a Gaussian prior on the masked
// parameters). Mini-batches carry the share 1/num_batches of the prior, so an
// epoch of batches adds it once.
class PenalizedFunction : public DifferentiableFunction {
 public:
  PenalizedFunction(const DifferentiableFunction& f, Eigen::VectorXd mask, double alpha);
  int num_parameters() const override { return f_.num_parameters(); }
  double Evaluate(const Eigen::VectorXd& w) const override;
  double EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const override;
  int num_samples() const override { return f_.num_samples(); }
  int num_batches(int batch_size) const override { return f_.num_batches(batch_size); }
  double EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order, int batch,
                                   int batch_size, Eigen::VectorXd* g) const override;

 private:
  const DifferentiableFunction& f_;
  Eigen::VectorXd mask_;
  double alpha_;
};

// Runs options.restarts optimizations, restart r starting from init(rng_r, w)
// with rng_r seeded by MixSeed(options.seed, r). Keeps the restart with the
// best validation loss (training loss without validation) in w.
TrainingSummary TrainWithRestarts(const DifferentiableFunction& train,
                                  const DifferentiableFunction* validation, const TrainOptions& options,
                                  const std::function<void(std::mt19937_64&, Eigen::VectorXd&)>& init,
                                  Eigen::VectorXd& w);

}  // namespace grasptune
