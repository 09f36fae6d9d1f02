// Adam (Kingma & Ba 2015) over shuffled mini-batches. The shuffle of epoch k
// is seeded from (options.seed, k), so runs repeat exactly.
#include <cmath>
#include <limits>

#include "nn/batching.h"
#include "nn/optimizers.h"
#include "nn/random.h"
#include "nn/training_monitor.h"

namespace grasptune {
namespace {
constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEps = 1e-8;
}

TrainingSummary AdamOptimizer::Optimize(const DifferentiableFunction& f, Eigen::VectorXd& w,
                                        const DifferentiableFunction* validation,
                                        const OptimizerOptions& options) const {
  TrainingMonitor monitor(name(), f, validation, options, w);
  const Eigen::Index n = w.size();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), g(n), w_prev;
  long long step = 0;
  const int batches = f.num_batches(options.batch_size);
  std::vector<int> order;  // this run's shuffle of the samples, redrawn every epoch
  for (int it = 1; it <= options.max_iterations; ++it) {
    w_prev = w;
    ShuffleOrder(order, f.num_samples(), MixSeed(options.seed, static_cast<unsigned long long>(it)));
    double epoch_loss = 0;
    for (int b = 0; b < batches; ++b) {
      epoch_loss += f.EvaluateBatchWithGradient(w, order, b, options.batch_size, &g);
      ++step;
      m = kBeta1 * m + (1 - kBeta1) * g;
      v = kBeta2 * v + (1 - kBeta2) * g.cwiseAbs2();
      const double c1 = 1 - std::pow(kBeta1, double(step)), c2 = 1 - std::pow(kBeta2, double(step));
      w.array() -= options.learning_rate * (m.array() / c1) / ((v.array() / c2).sqrt() + kEps);
    }
    // The epoch loss is the sum of the batch losses seen during the epoch (a
    // moving estimate); the exact loss at the end is in the summary.
    if (!std::isfinite(epoch_loss) || !w.allFinite()) {
      w = w_prev;
      monitor.NumericalFailure(it);
      break;
    }
    if (!monitor.Record(it, epoch_loss, std::numeric_limits<double>::infinity(), w)) break;
  }
  return monitor.Finish(w);
}

}  // namespace grasptune
