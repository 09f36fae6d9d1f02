#include "nn/training.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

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

bool TrainOptions::IsValid(std::string* error) const {
  auto bad = [error](std::string msg) {
    if (error) *error = std::move(msg);
    return false;
  };
  if (restarts < 1) return bad(fmt::format("restarts must be >= 1 (got {})", restarts));
  if (!(weight_decay >= 0) || !std::isfinite(weight_decay))
    return bad(fmt::format("weight_decay must be finite and >= 0 (got {})", weight_decay));
  if (!(sigma_floor >= 0) || !(sigma_floor < 1e6))
    return bad(fmt::format("sigma_floor must be in [0, 1e6) (got {})", sigma_floor));
  return optimizer_options.IsValid(error);
}

PenalizedFunction::PenalizedFunction(const DifferentiableFunction& f, Eigen::VectorXd mask, double alpha)
    : f_(f), mask_(std::move(mask)), alpha_(alpha) {
  GT_CHECK(mask_.size() == f.num_parameters());
}

double PenalizedFunction::Evaluate(const Eigen::VectorXd& w) const {
  return f_.Evaluate(w) + 0.5 * alpha_ * (mask_.array() * w.array().square()).sum();
}

double PenalizedFunction::EvaluateWithGradient(const Eigen::VectorXd& w, Eigen::VectorXd* g) const {
  const double e = f_.EvaluateWithGradient(w, g);
  g->array() += alpha_ * mask_.array() * w.array();
  return e + 0.5 * alpha_ * (mask_.array() * w.array().square()).sum();
}

double PenalizedFunction::EvaluateBatchWithGradient(const Eigen::VectorXd& w, const std::vector<int>& order,
                                                    int batch, int batch_size, Eigen::VectorXd* g) const {
  const double share = alpha_ / f_.num_batches(batch_size);
  const double e = f_.EvaluateBatchWithGradient(w, order, batch, batch_size, g);
  g->array() += share * mask_.array() * w.array();
  return e + 0.5 * share * (mask_.array() * w.array().square()).sum();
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
    // A diverged restart (non-finite score) ranks last, so any finite one
    // replaces it; strictly better only, so the earliest restart wins ties.
    double score = validation ? s.best_validation_loss : s.final_loss;
    if (!std::isfinite(score)) score = std::numeric_limits<double>::infinity();
    if (best_w.size() == 0 || score < best_score) {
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
