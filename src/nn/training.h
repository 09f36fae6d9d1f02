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

// Runs options.restarts optimizations, restart r starting from init(rng_r, w)
// with rng_r seeded by MixSeed(options.seed, r). Keeps the restart with the
// best validation loss (training loss without validation) in w.
TrainingSummary TrainWithRestarts(const DifferentiableFunction& train,
                                  const DifferentiableFunction* validation, const TrainOptions& options,
                                  const std::function<void(std::mt19937_64&, Eigen::VectorXd&)>& init,
                                  Eigen::VectorXd& w);

}  // namespace grasptune
