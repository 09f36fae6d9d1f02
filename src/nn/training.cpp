#include "nn/training.h"

#include <cmath>
#include <limits>

#include "nn/random.h"
#include "util/error.h"
#include "util/progress.h"

namespace grasptune {

void CheckTrainingData(const std::string& what, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                       int inputs, int outputs, bool allow_empty) {
  if (x.rows() != t.rows())
    Fail("{}: {} input rows but {} target rows", what, x.rows(), t.rows());
  if (x.rows() == 0) {
    if (allow_empty) return;
    Fail("{}: no samples", what);
  }
  if (x.cols() != inputs) Fail("{}: inputs have {} columns, the network expects {}", what, x.cols(), inputs);
  if (t.cols() != outputs) Fail("{}: targets have {} columns, the network expects {}", what, t.cols(), outputs);
  if (!x.allFinite()) Fail("{}: inputs contain non-finite values", what);
  if (!t.allFinite()) Fail("{}: targets contain non-finite values", what);
}

TrainingSummary TrainWithRestarts(const DifferentiableFunction& train,
                                  const DifferentiableFunction* validation, const TrainOptions& options,
                                  const std::function<void(std::mt19937_64&, Eigen::VectorXd&)>& init,
                                  Eigen::VectorXd& w) {
  if (options.restarts < 1) Fail("training needs at least one restart (got {})", options.restarts);
  Stopwatch clock;
  auto optimizer = MakeOptimizer(options.optimizer);
  TrainingSummary best;
  Eigen::VectorXd best_w;
  double best_score = std::numeric_limits<double>::infinity();
  for (int r = 0; r < options.restarts; ++r) {
    const unsigned long long seed = MixSeed(options.seed, static_cast<unsigned long long>(r));
    std::mt19937_64 rng(seed);
    Eigen::VectorXd trial(train.num_parameters());
    init(rng, trial);
    OptimizerOptions oo = options.optimizer_options;
    oo.seed = seed;
    TrainingSummary s = optimizer->Optimize(train, trial, validation, oo);
    const double score = validation ? s.best_validation_loss : s.final_loss;
    // Strictly better only, so the earliest restart wins ties (reproducible).
    if (best_w.size() == 0 || (std::isfinite(score) && score < best_score)) {
      best_score = score;
      best = std::move(s);
      best.best_restart = r;
      best_w = std::move(trial);
    }
  }
  w = std::move(best_w);
  best.restarts = options.restarts;
  best.seed = options.seed;
  best.seconds = clock.Seconds();
  return best;
}

}  // namespace grasptune
